#pragma once
// The scene graph of seed 000 (section IV): nodes are planar surfaces of a
// frame, in the robot base frame; the graph starts fully connected and each
// edge carries what edge constraints need (adjacency, shared boundary).
//
// The graph is a lazy view over the segmentation. Building it gathers each
// surface's pixels and points (and the frame's points); every other feature
// (centroid, plane, extents, contour, the band around a surface, a pair's
// adjacency) is computed the first time something asks for it and kept for
// the frame, so a surface that fails a cheap constraint costs only that
// constraint's work (seed 000 section V). The memo makes a graph unfit to
// share between threads; ForgetFeatures() returns it to its built state (to
// time checking orders from the same start).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <array>
#include <vector>

#include "detector/graph/plane_segmentation.h"
#include "sim/rgbd_frame.h"

namespace seeksim::detector::graph {

// The features of a surface that are computed on demand, as bit flags; each
// names the SurfaceNode fields it fills.
namespace feature {
constexpr unsigned kCentroid = 1u << 0;  // centroid_B
constexpr unsigned kPlane = 1u << 1;     // normal_B, axis1_B, axis2_B (PCA); needs the centroid
constexpr unsigned kExtents = 1u << 2;   // extent1, extent2, centre_B; needs the plane
constexpr unsigned kContour = 1u << 3;   // contour
constexpr unsigned kBand = 1u << 4;      // the pixels near the surface, for adjacency; needs the centroid
constexpr unsigned kAll = (1u << 5) - 1;
constexpr int kCount = 5;
// `features` with every feature they need.
unsigned WithDependencies(unsigned features);
}  // namespace feature

struct SurfaceNode {
  int id = -1;
  // Computed when the graph is built.
  std::vector<cv::Point> pixels;            // inlier pixels
  std::vector<Eigen::Vector3d> points_B;    // their points in the base frame
  cv::Rect bbox;                            // of the pixels
  // Computed on demand (NaN or empty until then; see feature::).
  Eigen::Vector3d centroid_B = Eigen::Vector3d::Zero();  // mean of the points (denser where nearer)
  Eigen::Vector3d centre_B = Eigen::Vector3d::Zero();    // middle of the extents: the surface's centre
  Eigen::Vector3d normal_B = Eigen::Vector3d::UnitZ();  // unit, towards the camera
  Eigen::Vector3d axis1_B = Eigen::Vector3d::UnitX();   // first principal direction
  Eigen::Vector3d axis2_B = Eigen::Vector3d::UnitY();   // second
  double extent1 = 0, extent2 = 0;          // m, full extents along axis1 / axis2 (extent1 >= extent2)
  std::vector<cv::Point> contour;           // outer image contour, every boundary pixel
};

// How often each feature was computed since the graph was built or last forgot its features.
struct FeatureCounts {
  std::array<long, feature::kCount> node{};  // by bit index of feature::
  long adjacency = 0;                        // pairs whose adjacency was measured
};

struct SurfaceEdge {
  int a = -1, b = -1;
  bool adjacent = false;        // the surfaces touch in the image and in 3D
  double shared_boundary = 0;   // m, length of boundary where they touch
};

class SceneGraph {
 public:
  // Segments `frame` (on every grid_step()-th pixel: options.downsample, for the frame's width as
  // SegmentationOptions::ForWidth scales it), builds nodes with
  // PCA in the base frame (X_BC of the frame) and all edges. Pixel
  // coordinates of the graph (pixels, contours, labels) are those of the
  // downsampled image.
  static SceneGraph Build(const sim::SensorFrame& frame, const SegmentationOptions& options = {});
  // From given segment labels (tests, other segmenters).
  static SceneGraph FromLabels(const sim::SensorFrame& frame, const cv::Mat& labels, int count);
  // From nodes and edges built by hand (tests); edges default to not adjacent; the labels are the
  // nodes' pixels on the grid of `points_B`.
  static SceneGraph FromParts(std::vector<SurfaceNode> nodes, const std::vector<SurfaceEdge>& edges,
                              cv::Mat points_B = cv::Mat());

  // Surface s with at least `features` computed (feature:: flags).
  const SurfaceNode& node(int s, unsigned features = feature::kAll) const;
  // Every surface with every feature.
  const std::vector<SurfaceNode>& nodes() const;
  // The pair's adjacency and shared boundary, measured on first use.
  const SurfaceEdge& edge(int a, int b) const;
  // Whether a and b come near enough in the image to be measured at all (cheap; false: not adjacent).
  bool MayTouch(int a, int b) const;
  int size() const { return static_cast<int>(nodes_.size()); }
  // Back to the state after building: every on-demand feature forgotten, the counts zeroed.
  void ForgetFeatures() const;
  const FeatureCounts& feature_counts() const { return counts_; }
  // The frame's points in the base frame (organized, NaN invalid) for constraints that look around a surface.
  const cv::Mat& points_B() const { return points_B_; }
  const cv::Mat& labels() const { return labels_; }
  // The frame at its own resolution (colour, intrinsics, pose) for constraints that look at colour,
  // and how many of its pixels one grid pixel spans: Build keeps the frame it was given;
  // FromLabels the grid's frame (step 1) unless AttachFullFrame gives the full one. Empty images
  // for graphs built FromParts.
  const sim::SensorFrame& full_frame() const { return full_frame_; }
  int grid_step() const { return grid_step_; }
  void AttachFullFrame(const sim::SensorFrame& full, int step);
  double segmentation_ms = 0;   // time of SegmentPlanes
  double build_ms = 0;          // time of the lazy graph's own work (points, pixel lists), no feature

 private:
  void Compute(int s, unsigned features) const;
  int Reach(int s) const;        // pixels: about 6 cm at the surface's depth
  cv::Rect BandBox(int s) const;

  mutable std::vector<SurfaceNode> nodes_;
  mutable std::vector<unsigned> have_;         // feature:: flags computed, per node
  mutable std::vector<SurfaceEdge> edges_;     // n x n, row-major
  mutable std::vector<signed char> measured_;  // per edge: adjacency measured
  mutable std::vector<cv::Mat> band_;          // per node: pixels within Reach of it (on BandBox)
  mutable FeatureCounts counts_;
  cv::Mat points_B_;                           // CV_32FC3
  sim::SensorFrame full_frame_;                // images shared with the caller's frame
  int grid_step_ = 1;
  cv::Mat labels_;
  Eigen::Isometry3d X_BC_ = Eigen::Isometry3d::Identity();
  double fx_ = 1;
  unsigned built_ = 0;                         // features every node has from the start (FromParts: all)
  bool edges_built_ = false;                   // FromParts: the edges were given
};

// Every `step`-th pixel of a frame in each direction, with intrinsics to match.
sim::SensorFrame Subsample(const sim::SensorFrame& frame, int step);
// The other way: a label image (CV_32SC1) of a frame subsampled by `step` at the frame's `size`, each
// pixel taking the label of the subsampled pixel it fell on.
cv::Mat UpsampleLabels(const cv::Mat& labels, cv::Size size, int step);

// A full-resolution frame's planes as the scene graph finds them: a calibrated lens's frame seen as the
// pinhole image of its K, the options for its width (ForWidth), the frame subsampled to their grid
// and segmented there (SegmentPlanes with OnDownsampledGrid).
struct GridSegmentation {
  sim::SensorFrame frame;       // on the grid
  SegmentationOptions options;  // for the full frame's width: options.downsample is the grid's step
  PlaneSegments planes;         // on the grid
  double ms = 0;                // subsampling and segmentation
};
GridSegmentation SegmentOnGrid(const sim::SensorFrame& full, const SegmentationOptions& given);

// Principal extents: PCA of points; axes, full extents (1st to 99th
// percentile along each) and the centre of that extent box (in the plane
// through the centroid).
void PrincipalExtents(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d& centroid, Eigen::Vector3d& axis1,
                      Eigen::Vector3d& axis2, Eigen::Vector3d& normal, double& extent1, double& extent2,
                      Eigen::Vector3d* centre = nullptr);

}  // namespace seeksim::detector::graph
