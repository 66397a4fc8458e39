#include "detector/graph/has_handle.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "detector/graph/constraint_params.h"

namespace seeksim::detector::graph {

HasHandleConstraint::HasHandleConstraint(const YAML::Node& e, const std::string& w)
    : offset_(internal::LengthRange(e, "offset", w)),
      length_(internal::LengthRange(e, "length", w)),
      min_points_(yaml::IntegerIn(e, "min_points", 1, 1000000, w)),
      max_width_(internal::Length(e, "max_width", true, w)),
      margin_(internal::Length(e, "margin", false, w)) {
  internal::CheckKeys(e, {"type", "offset", "length", "min_points", "max_width", "margin"}, w);
}

std::optional<Eigen::Vector3d> HasHandleConstraint::FindHandle(const SceneGraph& g, const SurfaceNode& n) const {
  // Pixels around the surface's image box whose points stand off its plane.
  const cv::Mat& P = g.points_B();
  const cv::Rect grown = cv::Rect(n.bbox.x - n.bbox.width / 2, n.bbox.y - n.bbox.height / 4, n.bbox.width * 2,
                                  n.bbox.height * 3 / 2) &
                         cv::Rect(0, 0, P.cols, P.rows);
  // The face's in-plane horizontal and vertical directions: the handle is a
  // horizontal bar, so it may run past a (fragmented) face sideways by 10 cm,
  // but must stay `margin` inside it vertically (what stands at a box's foot,
  // such as the floor, is no handle).
  Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(n.normal_B);
  if (across.norm() < 1e-6) across = n.axis1_B;
  across.normalize();
  const Eigen::Vector3d up = n.normal_B.cross(across).normalized();
  double lo_up = INFINITY, hi_up = -INFINITY, lo_across = INFINITY, hi_across = -INFINITY;
  for (const Eigen::Vector3d& q : n.points_B) {
    const Eigen::Vector3d d = q - n.centroid_B;
    lo_up = std::min(lo_up, d.dot(up)), hi_up = std::max(hi_up, d.dot(up));
    lo_across = std::min(lo_across, d.dot(across)), hi_across = std::max(hi_across, d.dot(across));
  }
  cv::Mat mask = cv::Mat::zeros(grown.size(), CV_8UC1);
  for (int v = 0; v < grown.height; ++v) {
    for (int u = 0; u < grown.width; ++u) {
      const cv::Vec3f& p = P.at<cv::Vec3f>(grown.y + v, grown.x + u);
      if (!std::isfinite(p[0])) continue;
      const Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]) - n.centroid_B;
      if (!internal::In(d.dot(n.normal_B), offset_)) continue;
      const double a = d.dot(across), h = d.dot(up);
      if (h < lo_up + margin_ || h > hi_up - margin_ || a < lo_across - 0.1 || a > hi_across + 0.1) continue;
      mask.at<unsigned char>(v, u) = 255;
    }
  }
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  // Largest components first: a post or a speck must not stand in for the bar.
  std::vector<int> order;
  for (int c = 1; c < count; ++c) order.push_back(c);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return stats.at<int>(a, cv::CC_STAT_AREA) > stats.at<int>(b, cv::CC_STAT_AREA);
  });
  for (int c : order) {
    if (stats.at<int>(c, cv::CC_STAT_AREA) < min_points_) break;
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
