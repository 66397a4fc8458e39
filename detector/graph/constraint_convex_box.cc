// The convex_box constraint (seed 000 Tables I and II).

#include <Eigen/Geometry>
#include <cmath>

#include "detector/graph/constraint_kinds.h"
#include "detector/graph/constraint_params.h"
#include "sim/check.h"

namespace seeksim::detector::graph::internal {
namespace {

// Convex_box (seed 000 Fig. 4): the surfaces do not span one plane, neither
// cuts the other, they share enough boundary, and they form a convex box:
// each surface lies behind the other's plane (on the side away from its normal).
class ConvexBoxConstraint final : public Constraint {
 public:
  ConvexBoxConstraint(const YAML::Node& e, const std::string& w)
      : min_shared_(Length(e, "min_shared_boundary", false, w)), tolerance_(Length(e, "tolerance", false, w)) {
    CheckKeys(e, {"type", "min_shared_boundary", "tolerance"}, w);
  }
  std::string type() const override { return "convex_box"; }
  Kind kind() const override { return Kind::kEdge; }
  unsigned node_features() const override { return feature::kPlane; }
  bool reads_adjacency() const override { return true; }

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

std::unique_ptr<Constraint> MakeConvexBox(const YAML::Node& entry, const std::string& where) {
  return std::make_unique<ConvexBoxConstraint>(entry, where);
}

}  // namespace seeksim::detector::graph::internal
