// The rectangle constraint: a face of a box or a board. Two measures, both of which must hold:
//  - fill: of the pixels inside the convex hull of the surface's image outline, the fraction that are
//    the surface's own or show something in front of its plane (an occluder: an object standing on a
//    box's top); a hand (the gaps between its fingers show what is behind it) or a ragged fragment
//    fills less;
//  - rectangularity: the convex hull of its outline in its own plane (metres, so an oblique view keeps
//    the shape) over the smallest rectangle around that outline: 1 for a rectangle, 0.5 for a
//    right triangle, pi/4 for a disc. A face with a corner hidden by something in front of it loses
//    that corner here, so the box template asks only 0.75, which a disc passes;
//  - straight edges (optional, min_straight_edges): of the outline's free edge (its pixels beside
//    neither the image's border nor an occluder), the share that lies within a tolerance (6% of the
//    rectangle's short side, at least 1 cm) of the smallest rectangle's sides, in the plane: about 1
//    for a rectangle however much of it is hidden or cut off, 0.57 for a disc or a cut disc.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "detector/graph/constraint_kinds.h"
#include "detector/graph/constraint_params.h"
#include "detector/graph/hand_shape.h"
#include "sim/check.h"

namespace seeksim::detector::graph::internal {
namespace {

class RectangleConstraint final : public Constraint {
 public:
  RectangleConstraint(const YAML::Node& e, const std::string& w)
      : min_fill_(Number(e, "min_fill", w)), min_rectangularity_(Number(e, "min_rectangularity", w)),
        min_straight_edges_(e["min_straight_edges"] ? Number(e, "min_straight_edges", w) : 0.0),
        occluder_distance_(Length(e, "occluder_distance", true, w)) {
    CheckKeys(e, {"type", "min_fill", "min_rectangularity", "min_straight_edges", "occluder_distance"}, w);
    SEEKSIM_THROW_UNLESS(min_straight_edges_ >= 0 && min_straight_edges_ <= 1,
                         w << ": field 'min_straight_edges' = " << ExactNumber(min_straight_edges_) << " must be in [0, 1]");
    for (const auto& [key, v] : {std::pair{"min_fill", min_fill_}, std::pair{"min_rectangularity", min_rectangularity_}}) {
      SEEKSIM_THROW_UNLESS(v > 0 && v <= 1, w << ": field '" << key << "' = " << ExactNumber(v) << " must be in (0, 1]");
    }
  }
  std::string type() const override { return "rectangle"; }
  Kind kind() const override { return Kind::kNode; }
  unsigned node_features() const override { return feature::kPlane | feature::kContour; }

 protected:
  bool DoCheckNode(const SceneGraph& g, const SurfaceNode& n) const override {
    if (n.contour.size() < 8) return false;
    // The outline in the plane and the smallest rectangle around it, once for both measures.
    std::vector<cv::Point> pixels;
    const std::vector<cv::Point2f> outline = PlanarOutline(g, n, &pixels);
    if (outline.size() < 8) return false;
    const cv::RotatedRect box = cv::minAreaRect(outline);
    return Rectangularity(outline, box) >= min_rectangularity_ && Fill(g, n) >= min_fill_ &&
           (min_straight_edges_ <= 0 || StraightEdges(g, n, outline, pixels, box) >= min_straight_edges_);
  }

 private:
  // Whether the pixel (u, v) shows something in front of n's plane by more than occluder_distance.
  bool Occludes(const SceneGraph& g, const SurfaceNode& n, int u, int v) const {
    if (u < 0 || v < 0 || u >= g.points_B().cols || v >= g.points_B().rows || g.labels().at<int>(v, u) == n.id) return false;
    const cv::Vec3f& p = g.points_B().at<cv::Vec3f>(v, u);
    return std::isfinite(p[0]) && (Eigen::Vector3d(p[0], p[1], p[2]) - n.centroid_B).dot(n.normal_B) > occluder_distance_;
  }

  static double Rectangularity(const std::vector<cv::Point2f>& outline, const cv::RotatedRect& box) {
    std::vector<cv::Point2f> hull;
    cv::convexHull(outline, hull);
    const double rect = static_cast<double>(box.size.width) * box.size.height;
    return rect > 0 ? std::abs(cv::contourArea(hull)) / rect : 0;
  }

  // `outline[i]` is the point of contour pixel `pixels[i]`; `box` the smallest rectangle around the outline.
  double StraightEdges(const SceneGraph& g, const SurfaceNode& n, const std::vector<cv::Point2f>& outline,
                       const std::vector<cv::Point>& pixels, const cv::RotatedRect& box) const {
    const cv::Mat& points = g.points_B();
    std::vector<cv::Point2f> free;
    for (size_t i = 0; i < outline.size(); ++i) {
      const cv::Point& px = pixels[i];
      bool hidden = px.x == 0 || px.y == 0 || px.x == points.cols - 1 || px.y == points.rows - 1;
      for (int dv = -1; dv <= 1 && !hidden; ++dv) {
        for (int du = -1; du <= 1 && !hidden; ++du) hidden = Occludes(g, n, px.x + du, px.y + dv);
      }
      if (!hidden) free.push_back(outline[i]);
    }
    // Too little free edge to judge (a face seen mostly through its occluders): no objection.
    if (free.size() < std::max<size_t>(8, outline.size() / 4)) return 1;
    cv::Point2f corner[4];
    box.points(corner);
    // The rectangle's frame from its corners: axes along two adjacent sides, half-lengths a and b.
    const Eigen::Vector2d o(box.center.x, box.center.y), side1(corner[1].x - corner[0].x, corner[1].y - corner[0].y),
        side2(corner[2].x - corner[1].x, corner[2].y - corner[1].y);
    const double a = 0.5 * side1.norm(), b = 0.5 * side2.norm();
    if (a <= 0 || b <= 0) return 0;
    const Eigen::Vector2d e1 = side1 / (2 * a), e2 = side2 / (2 * b);
    const double tolerance = std::max(0.01, 0.06 * 2 * std::min(a, b));
    size_t near = 0;
    for (const cv::Point2f& q : free) {
      const Eigen::Vector2d r = Eigen::Vector2d(q.x, q.y) - o;
      near += std::min(std::abs(a - std::abs(r.dot(e1))), std::abs(b - std::abs(r.dot(e2)))) <= tolerance;
    }
    return static_cast<double>(near) / free.size();
  }

  double Fill(const SceneGraph& g, const SurfaceNode& n) const {
    std::vector<cv::Point> image_hull;
    cv::convexHull(n.contour, image_hull);
    const cv::Rect bounds = cv::boundingRect(image_hull) & cv::Rect(0, 0, g.labels().cols, g.labels().rows);
    cv::Mat inside(bounds.size(), CV_8UC1, cv::Scalar(0));
    for (cv::Point& p : image_hull) p -= bounds.tl();
    cv::fillConvexPoly(inside, image_hull, cv::Scalar(255));
    long total = 0, filled = 0;
    for (int r = 0; r < bounds.height; ++r) {
      for (int c = 0; c < bounds.width; ++c) {
        if (!inside.at<unsigned char>(r, c)) continue;
        ++total;
        const int u = c + bounds.x, v = r + bounds.y;
        // The face's own pixel, or something in front of it hiding this part of the face.
        if (g.labels().at<int>(v, u) == n.id || Occludes(g, n, u, v)) ++filled;
      }
    }
    return total > 0 ? static_cast<double>(filled) / total : 0;
  }

  double min_fill_, min_rectangularity_, min_straight_edges_, occluder_distance_;
};

}  // namespace

std::unique_ptr<Constraint> MakeRectangle(const YAML::Node& entry, const std::string& where) {
  return std::make_unique<RectangleConstraint>(entry, where);
}

}  // namespace seeksim::detector::graph::internal
