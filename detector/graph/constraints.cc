// The constraint kinds of seed 000 Tables I and II, and their factory.

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <queue>

#include "detector/graph/constraint.h"
#include "detector/graph/constraint_params.h"
#include "detector/graph/has_handle.h"
#include "sim/check.h"

namespace seeksim::detector::graph {
namespace {

using internal::In;
using internal::Number;
using internal::Range;
using internal::Vector;

// Size: the first two principal extents within ranges (seed 000 VI.C).
class SizeConstraint final : public Constraint {
 public:
  SizeConstraint(const YAML::Node& e, const std::string& w) : length_(Range(e, "length", w)), width_(Range(e, "width", w)) {}
  std::string type() const override { return "size"; }
  Kind kind() const override { return Kind::kNode; }

 protected:
  bool DoCheckNode(const SceneGraph&, const SurfaceNode& n) const override {
    return In(n.extent1, length_) && In(n.extent2, width_);
  }

 private:
  std::pair<double, double> length_, width_;
};

// Orientation: the normal along a direction ("up") or in the horizontal plane ("horizontal").
class OrientationConstraint final : public Constraint {
 public:
  OrientationConstraint(const YAML::Node& e, const std::string& w) : max_angle_(Number(e, "max_angle_deg", w) * M_PI / 180) {
    SEEKSIM_THROW_UNLESS(e["direction"], w << ": field 'direction' is missing");
    const std::string d = e["direction"].as<std::string>();
    SEEKSIM_THROW_UNLESS(d == "up" || d == "horizontal", w << ": field 'direction' = '" << d << "' must be up or horizontal");
    horizontal_ = d == "horizontal";
  }
  std::string type() const override { return "orientation"; }
  Kind kind() const override { return Kind::kNode; }

 protected:
  bool DoCheckNode(const SceneGraph&, const SurfaceNode& n) const override {
    const double elevation = std::asin(std::clamp(n.normal_B.z(), -1.0, 1.0));  // angle above the horizontal plane
    return horizontal_ ? std::abs(elevation) <= max_angle_ : (M_PI / 2 - elevation) <= max_angle_;
  }

 private:
  double max_angle_;
  bool horizontal_ = false;
};

// Location: the centroid inside an axis-aligned cuboid of the base frame.
class LocationConstraint final : public Constraint {
 public:
  LocationConstraint(const YAML::Node& e, const std::string& w) : min_(Vector(e, "min", w)), max_(Vector(e, "max", w)) {
    SEEKSIM_THROW_UNLESS((min_.array() <= max_.array()).all(), w << ": field 'min' must be <= 'max'");
  }
  std::string type() const override { return "location"; }
  Kind kind() const override { return Kind::kNode; }

 protected:
  bool DoCheckNode(const SceneGraph&, const SurfaceNode& n) const override {
    return (n.centroid_B.array() >= min_.array()).all() && (n.centroid_B.array() <= max_.array()).all();
  }

 private:
  Eigen::Vector3d min_, max_;
};

// Pairwise_vertical: adjacent and perpendicular.
class PairwiseVerticalConstraint final : public Constraint {
 public:
  PairwiseVerticalConstraint(const YAML::Node& e, const std::string& w) : tolerance_(Number(e, "max_angle_deg", w) * M_PI / 180) {}
  std::string type() const override { return "pairwise_vertical"; }
  Kind kind() const override { return Kind::kEdge; }

 protected:
  bool DoCheckEdge(const SceneGraph&, const SurfaceNode& a, const SurfaceNode& b, const SurfaceEdge& e) const override {
    const double angle = std::acos(std::clamp(std::abs(a.normal_B.dot(b.normal_B)), 0.0, 1.0));
    return e.adjacent && std::abs(angle - M_PI / 2) <= tolerance_;
  }

 private:
  double tolerance_;
};

// Convex_box (seed 000 Fig. 4): the surfaces do not span one plane, neither
// cuts the other, they share enough boundary, and they form a convex box:
// each surface lies behind the other's plane (on the side away from its normal).
class ConvexBoxConstraint final : public Constraint {
 public:
  ConvexBoxConstraint(const YAML::Node& e, const std::string& w)
      : min_shared_(Number(e, "min_shared_boundary", w)), tolerance_(Number(e, "tolerance", w)) {}
  std::string type() const override { return "convex_box"; }
  Kind kind() const override { return Kind::kEdge; }

 protected:
  bool DoCheckEdge(const SceneGraph&, const SurfaceNode& a, const SurfaceNode& b, const SurfaceEdge& e) const override {
    if (std::abs(a.normal_B.dot(b.normal_B)) > 0.9) return false;  // same plane
    if (e.shared_boundary < min_shared_) return false;             // Fig. 4(c)
    // Fraction of b's points in front of a's plane (and the reverse): a convex box keeps both near 0.
    auto in_front = [&](const SurfaceNode& p, const SurfaceNode& q) {
      int front = 0;
      for (size_t i = 0; i < q.points_B.size(); i += 4) front += (q.points_B[i] - p.centroid_B).dot(p.normal_B) > tolerance_;
      return 4.0 * front / std::max<size_t>(1, q.points_B.size());
    };
    // Fig. 4(b): one surface extends on both sides of the other's plane; 4(d): a concave corner puts it in front.
    return in_front(a, b) < 0.05 && in_front(b, a) < 0.05;
  }

 private:
  double min_shared_, tolerance_;
};

}  // namespace

std::unique_ptr<Constraint> MakeConstraint(const YAML::Node& entry, const std::string& where) {
  SEEKSIM_THROW_UNLESS(entry.IsMap(), where << ": a constraint must be a map with a 'type'");
  SEEKSIM_THROW_UNLESS(entry["type"], where << ": field 'type' is missing");
  const std::string type = entry["type"].as<std::string>();
  if (type == "size") return std::make_unique<SizeConstraint>(entry, where);
  if (type == "orientation") return std::make_unique<OrientationConstraint>(entry, where);
  if (type == "location") return std::make_unique<LocationConstraint>(entry, where);
  if (type == "has_handle") return std::make_unique<HasHandleConstraint>(entry, where);
  if (type == "pairwise_vertical") return std::make_unique<PairwiseVerticalConstraint>(entry, where);
  if (type == "convex_box") return std::make_unique<ConvexBoxConstraint>(entry, where);
  SEEKSIM_THROW(where << ": field 'type' = '" << type
                      << "' is not a constraint (size, orientation, location, has_handle, pairwise_vertical, convex_box)");
}

}  // namespace seeksim::detector::graph
