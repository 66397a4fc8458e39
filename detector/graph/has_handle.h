#pragma once
// Has_handle (seed 000 Table I): points in a 3D box in front of a surface
// (standing off its plane by `offset` along its normal; vertically within
// the surface, `margin` in from its edges; sideways up to 10 cm past it) form
// a connected component shaped like a horizontal handle: length in `length`,
// width at most `max_width`.

#include <optional>

#include "detector/graph/constraint.h"

namespace seeksim::detector::graph {

class HasHandleConstraint final : public Constraint {
 public:
  HasHandleConstraint(const YAML::Node& entry, const std::string& where);
  std::string type() const override { return "has_handle"; }
  Kind kind() const override { return Kind::kNode; }
  unsigned node_features() const override { return feature::kPlane; }
  // The centroid (base frame) of the largest handle-shaped component, if any.
  std::optional<Eigen::Vector3d> FindHandle(const SceneGraph& graph, const SurfaceNode& node) const;

 protected:
  bool DoCheckNode(const SceneGraph& graph, const SurfaceNode& node) const override {
    return FindHandle(graph, node).has_value();
  }

 private:
  std::pair<double, double> offset_, length_;
  int min_points_;
  double max_width_, margin_;
};

}  // namespace seeksim::detector::graph
