#pragma once
// The scene graph of seed 000 (section IV): nodes are planar surfaces of a
// frame, in the robot base frame; the graph starts fully connected and each
// edge carries what edge constraints need (adjacency, shared boundary).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <vector>

#include "detector/graph/plane_segmentation.h"
#include "sim/rgbd_frame.h"

namespace seeksim::detector::graph {

struct SurfaceNode {
  int id = -1;
  std::vector<cv::Point> pixels;            // inlier pixels
  std::vector<Eigen::Vector3d> points_B;    // their points in the base frame
  Eigen::Vector3d centroid_B = Eigen::Vector3d::Zero();  // mean of the points (denser where nearer)
  Eigen::Vector3d centre_B = Eigen::Vector3d::Zero();    // middle of the extents: the surface's centre
  Eigen::Vector3d normal_B = Eigen::Vector3d::UnitZ();  // unit, towards the camera
  Eigen::Vector3d axis1_B = Eigen::Vector3d::UnitX();   // first principal direction
  Eigen::Vector3d axis2_B = Eigen::Vector3d::UnitY();   // second
  double extent1 = 0, extent2 = 0;          // m, full extents along axis1 / axis2 (extent1 >= extent2)
  std::vector<cv::Point> contour;           // outer image contour, every boundary pixel
  cv::Rect bbox;
};

struct SurfaceEdge {
  int a = -1, b = -1;
  bool adjacent = false;        // the surfaces touch in the image and in 3D
  double shared_boundary = 0;   // m, length of boundary where they touch
};

class SceneGraph {
 public:
  // Segments `frame` (every options.downsample-th pixel), builds nodes with
  // PCA in the base frame (X_BC of the frame) and all edges. Pixel
  // coordinates of the graph (pixels, contours, labels) are those of the
  // downsampled image.
  static SceneGraph Build(const sim::SensorFrame& frame, const SegmentationOptions& options = {});
  // From given segment labels (tests, other segmenters).
  static SceneGraph FromLabels(const sim::SensorFrame& frame, const cv::Mat& labels, int count);
  // From nodes and edges built by hand (tests); edges default to not adjacent.
  static SceneGraph FromParts(std::vector<SurfaceNode> nodes, const std::vector<SurfaceEdge>& edges,
                              cv::Mat points_B = cv::Mat());

  const std::vector<SurfaceNode>& nodes() const { return nodes_; }
  const SurfaceEdge& edge(int a, int b) const;
  int size() const { return static_cast<int>(nodes_.size()); }
  // The frame's points in the base frame (organized, NaN invalid) for constraints that look around a surface.
  const cv::Mat& points_B() const { return points_B_; }
  const cv::Mat& labels() const { return labels_; }
  double segmentation_ms = 0;   // time of SegmentPlanes
  double build_ms = 0;          // time of the rest

 private:
  std::vector<SurfaceNode> nodes_;
  std::vector<SurfaceEdge> edges_;  // upper triangle, row-major
  cv::Mat points_B_;                // CV_32FC3
  cv::Mat labels_;
};

// Every `step`-th pixel of a frame in each direction, with intrinsics to match.
sim::SensorFrame Subsample(const sim::SensorFrame& frame, int step);

// Principal extents: PCA of points; axes, full extents (1st to 99th
// percentile along each) and the centre of that extent box (in the plane
// through the centroid).
void PrincipalExtents(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d& centroid, Eigen::Vector3d& axis1,
                      Eigen::Vector3d& axis2, Eigen::Vector3d& normal, double& extent1, double& extent2,
                      Eigen::Vector3d* centre = nullptr);

}  // namespace seeksim::detector::graph
