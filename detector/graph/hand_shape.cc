#include "detector/graph/hand_shape.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "detector/graph/constraint_params.h"
#include "sim/check.h"

namespace seeksim::detector::graph {

HandShapeConstraint::HandShapeConstraint(const YAML::Node& e, const std::string& w)
    : min_overlap_(internal::Number(e, "min_overlap", w)), max_solidity_(internal::Number(e, "max_solidity", w)) {
  internal::CheckKeys(e, {"type", "min_overlap", "max_solidity", "outline"}, w);
  SEEKSIM_THROW_UNLESS(min_overlap_ > 0 && min_overlap_ <= 1,
                       w << ": field 'min_overlap' = " << min_overlap_ << " must be in (0, 1]");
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

std::vector<cv::Point2f> PlanarOutline(const SceneGraph& graph, const SurfaceNode& node, std::vector<cv::Point>* pixels) {
  std::vector<cv::Point2f> out;
  if (pixels) pixels->clear();
  const cv::Mat& points = graph.points_B();
  for (const cv::Point& px : node.contour) {
    if (px.x < 0 || px.y < 0 || px.x >= points.cols || px.y >= points.rows) continue;
    const cv::Vec3f& p = points.at<cv::Vec3f>(px.y, px.x);
    if (!std::isfinite(p[0])) continue;
    const Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]) - node.centroid_B;
    out.emplace_back(static_cast<float>(d.dot(node.axis1_B)), static_cast<float>(d.dot(node.axis2_B)));
    if (pixels) pixels->push_back(px);
  }
  return out;
}

namespace {

// A polygon moved to its area centroid and turned so that its major principal axis is x.
std::vector<cv::Point2f> Canonical(const std::vector<cv::Point2f>& polygon) {
  const cv::Moments m = cv::moments(polygon);
  const double cx = m.m10 / m.m00, cy = m.m01 / m.m00;
  const double angle = 0.5 * std::atan2(2 * m.mu11, m.mu20 - m.mu02);
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<cv::Point2f> out;
  out.reserve(polygon.size());
  for (const cv::Point2f& p : polygon) {
    const double x = p.x - cx, y = p.y - cy;
    out.emplace_back(static_cast<float>(c * x + s * y), static_cast<float>(-s * x + c * y));
  }
  return out;
}

// Intersection over union of two polygons (metres), rasterized at 2 mm, or coarser where that would
// take more than 200 cells across (a floor tested for a hand).
double Overlap(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b) {
  const cv::Rect2f box = cv::boundingRect(a) | cv::boundingRect(b);
  const double cell = std::max(0.002, std::max(box.width, box.height) / 200.0);
  const cv::Size size(static_cast<int>(box.width / cell) + 3, static_cast<int>(box.height / cell) + 3);
  auto raster = [&](const std::vector<cv::Point2f>& poly) {
    std::vector<cv::Point> px;
    for (const cv::Point2f& p : poly) px.emplace_back(static_cast<int>((p.x - box.x) / cell) + 1, static_cast<int>((p.y - box.y) / cell) + 1);
    cv::Mat m = cv::Mat::zeros(size, CV_8UC1);
    cv::fillPoly(m, std::vector<std::vector<cv::Point>>{px}, cv::Scalar(1));
    return m;
  };
  const cv::Mat ma = raster(a), mb = raster(b);
  const double inter = cv::countNonZero(ma & mb), uni = cv::countNonZero(ma | mb);
  return uni > 0 ? inter / uni : 0;
}

}  // namespace

HandShapeConstraint::ShapeMeasure HandShapeConstraint::Measure(const SceneGraph& graph, const SurfaceNode& node) const {
  ShapeMeasure m;
  const std::vector<cv::Point2f> outline = PlanarOutline(graph, node);
  const double area = outline.size() >= 4 ? std::abs(cv::contourArea(outline)) : 0;
  if (area < 1e-6) return m;
  std::vector<cv::Point2f> hull;
  cv::convexHull(outline, hull);
  m.solidity = area / std::max(std::abs(cv::contourArea(hull)), area);
  // The principal axes align the two only roughly (a rounder palm turns them): the best overlap over a
  // few turns and then shifts of the reference around that alignment, for each flip.
  const std::vector<cv::Point2f> seen = Canonical(outline), reference = Canonical(outline_);
  auto moved = [&](float sx, float sy, double turn, cv::Point2f shift) {
    const double c = std::cos(turn), s = std::sin(turn);
    std::vector<cv::Point2f> out;
    out.reserve(reference.size());
    for (const cv::Point2f& p : reference) {
      const double x = sx * p.x, y = sy * p.y;
      out.emplace_back(static_cast<float>(c * x - s * y) + shift.x, static_cast<float>(s * x + c * y) + shift.y);
    }
    return out;
  };
  for (const float sx : {1.0f, -1.0f}) {
    for (const float sy : {1.0f, -1.0f}) {
      double best_turn = 0, best = -1;
      for (const double deg : {-10.0, -5.0, 0.0, 5.0, 10.0}) {
        const double o = Overlap(seen, moved(sx, sy, deg * M_PI / 180, {0, 0}));
        if (o > best) best = o, best_turn = deg * M_PI / 180;
      }
      for (const float dx : {-0.005f, 0.0f, 0.005f}) {
        for (const float dy : {-0.005f, 0.0f, 0.005f}) {
          if (dx != 0 || dy != 0) best = std::max(best, Overlap(seen, moved(sx, sy, best_turn, {dx, dy})));
        }
      }
      m.overlap = std::max(m.overlap, best);
    }
  }
  return m;
}

}  // namespace seeksim::detector::graph
