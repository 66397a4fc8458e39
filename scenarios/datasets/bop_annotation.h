#pragma once
// What a BOP dataset says about each object in a frame, by BOP's own definitions
// (bop_toolkit scripts/calc_gt_info.py):
//   the full silhouette is the object drawn alone, on a canvas of 3x the image's width and height
//   centred on it (so a truncated object's whole silhouette counts);
//   px_count_all   its pixels on that canvas;
//   px_count_valid its pixels inside the image with a depth measurement;
//   px_count_visib its pixels inside the image that BOP's visibility test (bop19 mode) keeps: the
//                  depth image has no value there, or its surface lies no more than 15 mm in front
//                  of the object's own along the pixel's ray (so a surface touching it does not hide
//                  it, and a sensor's missing depth does not either); mask_visib is these pixels;
//   visib_fract    px_count_visib / px_count_all;
//   bbox_obj, bbox_visib  [x, y, w, h] of the full silhouette (canvas coordinates relative to the
//                  image, so it may start left of or above it) and of the visible pixels, with
//                  w = xmax - xmin and h = ymax - ymin; [-1, -1, -1, -1] when nothing is visible.
// An object whose silhouette misses the canvas is not in the frame; one with nothing visible is
// kept (visib_fract 0). Objects are the catalogue's rigid links (object_catalogue.h), posed by
// their link frame, which is also the frame of their model (bop_models.h).

#include <Eigen/Geometry>
#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "scenarios/datasets/object_catalogue.h"
#include "sim/link_mesh.h"
#include "sim/renderer.h"
#include "sim/rgbd_frame.h"
#include "sim/rigid_links.h"
#include "sim/world.h"

namespace seeksim::scenarios {

// BOP's visibility tolerance (delta of calc_gt_info.py), mm.
constexpr double kVisibilityDelta_mm = 15;

// A BOP box: x, y, w, h.
using BopBox = std::array<int, 4>;
// The BOP box of the non-zero pixels of `mask` shifted by `origin`; [-1, -1, -1, -1] when none.
BopBox MaskBox(const cv::Mat& mask, cv::Point origin = {0, 0});

// A model's frame is BOP's: the link's frame moved to the centre of the model's 3D bounding box
// (p_link = p_model + centre), so methods that assume centred models (the BOP format document's
// convention) read seeksim's datasets as they read the others.
struct BopModel {
  CatalogueEntry entry;
  sim::TriangleMesh mesh;           // in the model frame, metres, at the entry's scale
  Eigen::Vector3d centre{0, 0, 0};  // the bounding box's centre in the link frame, metres
  // Symmetries where they are plain: a link of untextured solids of revolution about one line
  // parallel to its z axis (that line's point at z = 0, metres), or a single untextured box (its
  // half turns about its three axes).
  std::vector<Eigen::Vector3d> continuous_z;                           // 0 or 1 offsets (model frame)
  std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>> discrete;
};

struct BopInstance {
  int obj_id = 0;
  Eigen::Isometry3d X_CM = Eigen::Isometry3d::Identity();  // model frame (see BopModel) in the optical frame
  cv::Mat mask;        // CV_8UC1 of the image's size: the full silhouette inside the image
  cv::Mat mask_visib;  // CV_8UC1: the visible pixels
  int px_count_all = 0, px_count_valid = 0, px_count_visib = 0;
  double visib_fract = 0;
  BopBox bbox_obj{-1, -1, -1, -1}, bbox_visib{-1, -1, -1, -1};
};

class BopAnnotator {
 public:
  // `world` as loaded (every object at its nominal geometry): its links are matched to `catalogue`
  // (a top-level body that is neither a robot nor catalogued is an error naming it and `where`).
  BopAnnotator(const sim::World& world, const ObjectCatalogue& catalogue, const std::string& where);
  // Every catalogue object this world can show (each scale of a link), by obj_id.
  const std::vector<BopModel>& models() const { return models_; }
  // The instances in `frame` (rendered from `world` in its current state). Throws when
  // a link's geometry is at a scale the catalogue lacks, or changed other than by a uniform scale.
  // `depth_mm` is the depth as written (0 = no measurement): px_count_valid counts against it.
  std::vector<BopInstance> Annotate(sim::World& world, sim::Renderer& renderer, const sim::RgbdFrame& frame,
                                    const cv::Mat& depth_mm) const;

 private:
  struct Link {
    sim::RigidLink link;
    std::vector<double> nominal_sizes;  // geom_size and geom_pos of its geoms, as loaded
    Eigen::AlignedBox3d box;            // of its mesh at scale 1, link frame
  };
  double ScaleOf(const sim::World& world, const Link& l) const;
  std::vector<Link> links_;
  std::vector<BopModel> models_;
  const ObjectCatalogue& catalogue_;
  std::string where_;
};

}  // namespace seeksim::scenarios
