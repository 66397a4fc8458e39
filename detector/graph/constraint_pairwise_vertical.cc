// The pairwise_vertical constraint (seed 000 Tables I and II).

#include <Eigen/Geometry>
#include <cmath>

#include "detector/graph/constraint_kinds.h"
#include "detector/graph/constraint_params.h"
#include "sim/check.h"

namespace seeksim::detector::graph::internal {
namespace {

// Pairwise_vertical: adjacent and perpendicular.
class PairwiseVerticalConstraint final : public Constraint {
 public:
  PairwiseVerticalConstraint(const YAML::Node& e, const std::string& w) : tolerance_(AngleDeg(e, "max_angle_deg", w) * M_PI / 180) {
    CheckKeys(e, {"type", "max_angle_deg"}, w);
  }
  std::string type() const override { return "pairwise_vertical"; }
  Kind kind() const override { return Kind::kEdge; }
  unsigned node_features() const override { return feature::kPlane; }
  bool reads_adjacency() const override { return true; }

 protected:
  bool DoCheckEdge(const SceneGraph&, const SurfaceNode& a, const SurfaceNode& b, const SurfaceEdge& e) const override {
    const double angle = std::acos(std::clamp(std::abs(a.normal_B.dot(b.normal_B)), 0.0, 1.0));
    return e.adjacent && std::abs(angle - M_PI / 2) <= tolerance_;
  }

 private:
  double tolerance_;
};

}  // namespace

std::unique_ptr<Constraint> MakePairwiseVertical(const YAML::Node& entry, const std::string& where) {
  return std::make_unique<PairwiseVerticalConstraint>(entry, where);
}

}  // namespace seeksim::detector::graph::internal
