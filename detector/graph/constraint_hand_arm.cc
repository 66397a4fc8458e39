// The hand-arm relationship (seed 000 Table II): an edge (arm, hand).

#include <Eigen/Geometry>
#include <cmath>

#include "detector/graph/constraint_kinds.h"
#include "detector/graph/constraint_params.h"
#include "sim/check.h"

namespace seeksim::detector::graph::internal {
namespace {

// The hand lies beyond one end of the arm, close to it and along its direction:
// with a = the arm's first principal axis turned towards the hand,
//   gap    = (hand centre - arm centre) . a - arm length / 2  in `gap`,
//   offset = distance of the hand centre from the arm's axis  <= max_offset,
//   angle between the hand's first axis and a (either sense)  <= max_angle_deg.
class HandArmConstraint final : public Constraint {
 public:
  HandArmConstraint(const YAML::Node& e, const std::string& w)
      : gap_(Range(e, "gap", w)), max_offset_(Length(e, "max_offset", true, w)), max_angle_deg_(AngleDeg(e, "max_angle_deg", w)) {
    CheckKeys(e, {"type", "gap", "max_offset", "max_angle_deg"}, w);
  }
  std::string type() const override { return "hand_arm_relationship"; }
  Kind kind() const override { return Kind::kEdge; }
  unsigned node_features() const override { return feature::kExtents; }

 protected:
  bool DoCheckEdge(const SceneGraph&, const SurfaceNode& arm, const SurfaceNode& hand, const SurfaceEdge&) const override {
    const Eigen::Vector3d d = hand.centre_B - arm.centre_B;
    Eigen::Vector3d a = arm.axis1_B.normalized();
    if (d.dot(a) < 0) a = -a;
    const double along = d.dot(a);
    if (!In(along - arm.extent1 / 2, gap_)) return false;
    if ((d - along * a).norm() > max_offset_) return false;
    return std::abs(hand.axis1_B.normalized().dot(a)) >= std::cos(max_angle_deg_ * M_PI / 180);
  }

 private:
  std::pair<double, double> gap_;
  double max_offset_, max_angle_deg_;
};

}  // namespace

std::unique_ptr<Constraint> MakeHandArmRelationship(const YAML::Node& entry, const std::string& where) {
  return std::make_unique<HandArmConstraint>(entry, where);
}

}  // namespace seeksim::detector::graph::internal
