#pragma once
// Ground truth for scoring and labels (never for detectors or planners):
// every top-level body's pose, its oriented 3D box, and its visible pixels in a frame.

#include <Eigen/Geometry>
#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "sim/rgbd_frame.h"
#include "sim/world.h"

namespace seeksim::sim {

struct ObjectTruth {
  std::string name;     // body name
  int body = -1;        // top-level body id
  Eigen::Isometry3d X_BO = Eigen::Isometry3d::Identity();  // body frame O in base B
  // Box around the subtree's geoms (planes excluded), axis-aligned in O.
  Eigen::Vector3d box_center_O = Eigen::Vector3d::Zero();
  Eigen::Vector3d box_half_extents = Eigen::Vector3d::Zero();
  // The 8 box corners in the base frame.
  std::array<Eigen::Vector3d, 8> BoxCornersInBase() const;
};

// The 8 corners X * (centre + (+-half_x, +-half_y, +-half_z)); corner i takes
// + on axis k when bit k of i is set.
std::array<Eigen::Vector3d, 8> BoxCorners(const Eigen::Isometry3d& X, const Eigen::Vector3d& centre,
                                          const Eigen::Vector3d& half);

struct VisibleTruth {
  ObjectTruth object;
  cv::Mat mask;               // CV_8UC1, 255 where a pixel shows this object's subtree
  int visible_pixels = 0;
  cv::Rect bbox;              // of the mask; empty when not visible
};

// Every child body of the world that has at least one non-plane geom in its subtree.
std::vector<ObjectTruth> ObjectsInWorld(const World& world);
// The same objects with their visible masks in `frame` (which must carry body labels).
std::vector<VisibleTruth> VisibleObjects(const World& world, const RgbdFrame& frame);

}  // namespace seeksim::sim
