#include "detector/graph/hand_shape.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "detector/graph/constraint_params.h"
#include "sim/check.h"

namespace seeksim::detector::graph {

HandShapeConstraint::HandShapeConstraint(const YAML::Node& e, const std::string& w)
    : max_distance_(internal::Number(e, "max_distance", w)), max_solidity_(internal::Number(e, "max_solidity", w)) {
  internal::CheckKeys(e, {"type", "max_distance", "max_solidity", "outline"}, w);
  SEEKSIM_THROW_UNLESS(max_distance_ > 0, w << ": field 'max_distance' = " << max_distance_ << " must be > 0");
  SEEKSIM_THROW_UNLESS(max_solidity_ > 0 && max_solidity_ <= 1,
                       w << ": field 'max_solidity' = " << max_solidity_ << " must be in (0, 1]");
  const YAML::Node outline = e["outline"];
  SEEKSIM_THROW_UNLESS(outline, w << ": field 'outline' is missing");
  SEEKSIM_THROW_UNLESS(outline.IsSequence() && outline.size() >= 4,
                       w << ": field 'outline' must be a list of at least 4 [x, y] points");
  for (size_t i = 0; i < outline.size(); ++i) {
    const YAML::Node p = outline[i];
    SEEKSIM_THROW_UNLESS(p.IsSequence() && p.size() == 2, w << ": field 'outline[" << i << "]' must be [x, y]");
    double x = 0, y = 0;
    try {
      x = p[0].as<double>();
      y = p[1].as<double>();
    } catch (const YAML::Exception&) {
      SEEKSIM_THROW(w << ": field 'outline[" << i << "]' is not a pair of numbers");
    }
    SEEKSIM_THROW_UNLESS(std::isfinite(x) && std::isfinite(y), w << ": field 'outline[" << i << "]' is not finite");
    outline_.emplace_back(static_cast<float>(x), static_cast<float>(y));
  }
  SEEKSIM_THROW_UNLESS(std::abs(cv::contourArea(outline_)) > 1e-6, w << ": field 'outline' encloses no area");
}

std::vector<cv::Point2f> PlanarOutline(const SceneGraph& graph, const SurfaceNode& node) {
  std::vector<cv::Point2f> out;
  const cv::Mat& points = graph.points_B();
  for (const cv::Point& px : node.contour) {
    if (px.x < 0 || px.y < 0 || px.x >= points.cols || px.y >= points.rows) continue;
    const cv::Vec3f& p = points.at<cv::Vec3f>(px.y, px.x);
    if (!std::isfinite(p[0])) continue;
    const Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]) - node.centroid_B;
    out.emplace_back(static_cast<float>(d.dot(node.axis1_B)), static_cast<float>(d.dot(node.axis2_B)));
  }
  return out;
}

HandShapeConstraint::ShapeMeasure HandShapeConstraint::Measure(const SceneGraph& graph, const SurfaceNode& node) const {
  ShapeMeasure m;
  const std::vector<cv::Point2f> outline = PlanarOutline(graph, node);
  const double area = outline.size() >= 4 ? std::abs(cv::contourArea(outline)) : 0;
  if (area < 1e-6) return m;
  m.distance = cv::matchShapes(outline, outline_, cv::CONTOURS_MATCH_I1, 0);
  std::vector<cv::Point2f> hull;
  cv::convexHull(outline, hull);
  m.solidity = area / std::max(std::abs(cv::contourArea(hull)), area);
  return m;
}

}  // namespace seeksim::detector::graph
