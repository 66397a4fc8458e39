#include "detector/graph/has_handle.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "detector/graph/constraint_params.h"

namespace seeksim::detector::graph {

HasHandleConstraint::HasHandleConstraint(const YAML::Node& e, const std::string& w)
    : offset_(internal::Range(e, "offset", w)),
      length_(internal::Range(e, "length", w)),
      min_points_(static_cast<int>(internal::Number(e, "min_points", w))),
      max_width_(internal::Number(e, "max_width", w)),
      margin_(internal::Number(e, "margin", w)) {}

std::optional<Eigen::Vector3d> HasHandleConstraint::FindHandle(const SceneGraph& g, const SurfaceNode& n) const {
  // Pixels in the surface's image box (grown by a quarter) whose points stand off its plane.
  const cv::Mat& P = g.points_B();
  const cv::Rect grown = cv::Rect(n.bbox.x - n.bbox.width / 4, n.bbox.y - n.bbox.height / 4, n.bbox.width * 3 / 2,
                                  n.bbox.height * 3 / 2) &
                         cv::Rect(0, 0, P.cols, P.rows);
  cv::Mat mask = cv::Mat::zeros(grown.size(), CV_8UC1);
  for (int v = 0; v < grown.height; ++v) {
    for (int u = 0; u < grown.width; ++u) {
      const cv::Vec3f& p = P.at<cv::Vec3f>(grown.y + v, grown.x + u);
      if (!std::isfinite(p[0])) continue;
      const Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]) - n.centroid_B;
      if (!internal::In(d.dot(n.normal_B), offset_)) continue;
      // Within the footprint shrunk by `margin` on each side: what stands in
      // front of a surface's edge (the floor at a box's foot) is no handle.
      if (std::abs(d.dot(n.axis1_B)) > n.extent1 / 2 - margin_ || std::abs(d.dot(n.axis2_B)) > n.extent2 / 2 - margin_) continue;
      mask.at<unsigned char>(v, u) = 255;
    }
  }
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  for (int c = 1; c < count; ++c) {
    if (stats.at<int>(c, cv::CC_STAT_AREA) < min_points_) continue;
    std::vector<Eigen::Vector3d> pts;
    for (int v = 0; v < labels.rows; ++v) {
      for (int u = 0; u < labels.cols; ++u) {
        if (labels.at<int>(v, u) != c) continue;
        const cv::Vec3f& p = P.at<cv::Vec3f>(grown.y + v, grown.x + u);
        pts.emplace_back(p[0], p[1], p[2]);
      }
    }
    Eigen::Vector3d centroid, a1, a2, normal;
    double e1 = 0, e2 = 0;
    PrincipalExtents(pts, centroid, a1, a2, normal, e1, e2);
    if (internal::In(e1, length_) && e2 <= max_width_) return centroid;
  }
  return std::nullopt;
}

}  // namespace seeksim::detector::graph
