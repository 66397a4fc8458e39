// The rectangle constraint: a face of a box or a board. Two measures, both of which must hold:
//  - fill: of the pixels inside the convex hull of the surface's image outline, the fraction that are
//    the surface's own or show something in front of its plane (an occluder: an object standing on a
//    box's top); a hand (the gaps between its fingers show what is behind it) or a ragged fragment
//    fills less;
//  - rectangularity: the convex hull of its outline in its own plane (metres, so an oblique view keeps
//    the shape) over the smallest rectangle around that outline: 1 for a rectangle, 0.5 for a
//    right triangle, pi/4 for a disc. A face with a corner hidden by something in front of it loses
//    that corner here, so the box template asks only 0.75 and cannot tell a disc from a rectangle.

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
        occluder_distance_(Length(e, "occluder_distance", true, w)) {
    CheckKeys(e, {"type", "min_fill", "min_rectangularity", "occluder_distance"}, w);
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
    return Rectangularity(g, n) >= min_rectangularity_ && Fill(g, n) >= min_fill_;
  }

 private:
  // Whether the pixel (u, v) shows something in front of n's plane by more than occluder_distance.
  bool Occludes(const SceneGraph& g, const SurfaceNode& n, int u, int v) const {
    if (u < 0 || v < 0 || u >= g.points_B().cols || v >= g.points_B().rows || g.labels().at<int>(v, u) == n.id) return false;
    const cv::Vec3f& p = g.points_B().at<cv::Vec3f>(v, u);
    return std::isfinite(p[0]) && (Eigen::Vector3d(p[0], p[1], p[2]) - n.centroid_B).dot(n.normal_B) > occluder_distance_;
  }

  double Rectangularity(const SceneGraph& g, const SurfaceNode& n) const {
    const std::vector<cv::Point2f> outline = PlanarOutline(g, n);
    if (outline.size() < 8) return 0;
    std::vector<cv::Point2f> hull;
    cv::convexHull(outline, hull);
    const cv::RotatedRect box = cv::minAreaRect(outline);
    const double rect = static_cast<double>(box.size.width) * box.size.height;
    return rect > 0 ? std::abs(cv::contourArea(hull)) / rect : 0;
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

  double min_fill_, min_rectangularity_, occluder_distance_;
};

}  // namespace

std::unique_ptr<Constraint> MakeRectangle(const YAML::Node& entry, const std::string& where) {
  return std::make_unique<RectangleConstraint>(entry, where);
}

}  // namespace seeksim::detector::graph::internal
