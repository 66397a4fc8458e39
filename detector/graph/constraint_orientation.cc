// The orientation constraint (seed 000 Tables I and II).

#include <Eigen/Geometry>
#include <cmath>

#include "detector/graph/constraint_kinds.h"
#include "detector/graph/constraint_params.h"
#include "sim/check.h"

namespace seeksim::detector::graph::internal {
namespace {

// Orientation: the normal along a direction ("up") or in the horizontal plane ("horizontal").
class OrientationConstraint final : public Constraint {
 public:
  OrientationConstraint(const YAML::Node& e, const std::string& w) : max_angle_(AngleDeg(e, "max_angle_deg", w) * M_PI / 180) {
    CheckKeys(e, {"type", "direction", "max_angle_deg"}, w);
    const std::string d = yaml::String(e, "direction", w);
    SEEKSIM_THROW_UNLESS(d == "up" || d == "horizontal", w << ": field 'direction' = '" << d << "' must be up or horizontal");
    horizontal_ = d == "horizontal";
  }
  std::string type() const override { return "orientation"; }
  Kind kind() const override { return Kind::kNode; }
  unsigned node_features() const override { return feature::kPlane; }

 protected:
  bool DoCheckNode(const SceneGraph&, const SurfaceNode& n) const override {
    const double elevation = std::asin(std::clamp(n.normal_B.z(), -1.0, 1.0));  // angle above the horizontal plane
    return horizontal_ ? std::abs(elevation) <= max_angle_ : (M_PI / 2 - elevation) <= max_angle_;
  }

 private:
  double max_angle_;
  bool horizontal_ = false;
};

}  // namespace

std::unique_ptr<Constraint> MakeOrientation(const YAML::Node& entry, const std::string& where) {
  return std::make_unique<OrientationConstraint>(entry, where);
}

}  // namespace seeksim::detector::graph::internal
