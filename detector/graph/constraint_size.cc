// The size constraint (seed 000 Tables I and II).

#include <Eigen/Geometry>
#include <cmath>

#include "detector/graph/constraint_kinds.h"
#include "detector/graph/constraint_params.h"
#include "sim/check.h"

namespace seeksim::detector::graph::internal {
namespace {

// Size: the first two principal extents within ranges (seed 000 VI.C).
class SizeConstraint final : public Constraint {
 public:
  SizeConstraint(const YAML::Node& e, const std::string& w) : length_(LengthRange(e, "length", w)), width_(LengthRange(e, "width", w)) {
    CheckKeys(e, {"type", "length", "width"}, w);
  }
  std::string type() const override { return "size"; }
  Kind kind() const override { return Kind::kNode; }
  unsigned node_features() const override { return feature::kExtents; }

 protected:
  bool DoCheckNode(const SceneGraph&, const SurfaceNode& n) const override {
    return In(n.extent1, length_) && In(n.extent2, width_);
  }

 private:
  std::pair<double, double> length_, width_;
};

}  // namespace

std::unique_ptr<Constraint> MakeSize(const YAML::Node& entry, const std::string& where) {
  return std::make_unique<SizeConstraint>(entry, where);
}

}  // namespace seeksim::detector::graph::internal
