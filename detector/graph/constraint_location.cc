// The location constraint (seed 000 Tables I and II).

#include <Eigen/Geometry>
#include <cmath>

#include "detector/graph/constraint_kinds.h"
#include "detector/graph/constraint_params.h"
#include "sim/check.h"

namespace seeksim::detector::graph::internal {
namespace {

// Location: the centroid inside an axis-aligned cuboid of the base frame.
class LocationConstraint final : public Constraint {
 public:
  LocationConstraint(const YAML::Node& e, const std::string& w) : min_(Vector(e, "min", w)), max_(Vector(e, "max", w)) {
    CheckKeys(e, {"type", "min", "max"}, w);
    SEEKSIM_THROW_UNLESS((min_.array() <= max_.array()).all(), w << ": field 'min' must be <= 'max'");
  }
  std::string type() const override { return "location"; }
  Kind kind() const override { return Kind::kNode; }
  unsigned node_features() const override { return feature::kCentroid; }

 protected:
  bool DoCheckNode(const SceneGraph&, const SurfaceNode& n) const override {
    return (n.centroid_B.array() >= min_.array()).all() && (n.centroid_B.array() <= max_.array()).all();
  }

 private:
  Eigen::Vector3d min_, max_;
};

}  // namespace

std::unique_ptr<Constraint> MakeLocation(const YAML::Node& entry, const std::string& where) {
  return std::make_unique<LocationConstraint>(entry, where);
}

}  // namespace seeksim::detector::graph::internal
