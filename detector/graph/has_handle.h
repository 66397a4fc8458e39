#pragma once
// Has_handle (seed 000 Table I), found by depth or, where depth cannot resolve a handle's relief,
// by colour:
//  - by depth (the default): points in a 3D box in front of a surface (standing off its plane by
//    `offset` along its normal; vertically within the surface, `margin` in from its edges; sideways
//    up to 10 cm past it) form a connected component shaped like a horizontal handle: length in
//    `length`, width at most `max_width`, at least `min_points` points;
//  - by colour (`by: colour`): a bar darker than the surface around it (by `min_contrast` of the
//    local median brightness), on the full-resolution image inside the surface (`margin` in from its
//    outline), measured on the surface's plane: length in `length`, width (its middle cross-sections',
//    not its feet's) at most `max_width`, at least 3 times longer than wide, along `direction`
//    (vertical, horizontal or any, within 20 deg); on the surface by depth (most of it with depth,
//    its median within 12 cm of the plane); darker than the surface on both its sides (the darker
//    side of a step is not); and alone: the line it lies on does not go on past its ends (a gap
//    between doors, a frame's edge does). Bar handles 3-4 m away, whose 2-4 cm of relief a Kinect's
//    depth steps hide, are found this way.

#include <optional>
#include <vector>

#include "detector/graph/constraint.h"

namespace seeksim::detector::graph {

struct FoundHandle {
  Eigen::Vector3d centre_B = Eigen::Vector3d::Zero();  // on the surface's plane (colour) or the bar's centroid (depth)
  cv::Point2d pixel;                                   // full-resolution image (colour) or graph grid (depth)
  double length = 0, width = 0;                        // m
};

class HasHandleConstraint final : public Constraint {
 public:
  HasHandleConstraint(const YAML::Node& entry, const std::string& where);
  std::string type() const override { return "has_handle"; }
  Kind kind() const override { return Kind::kNode; }
  unsigned node_features() const override { return feature::kPlane; }
  // The centroid (base frame) of the largest handle-shaped component, if any.
  std::optional<Eigen::Vector3d> FindHandle(const SceneGraph& graph, const SurfaceNode& node) const;
  // Every handle on the surface, largest first.
  std::vector<FoundHandle> FindHandles(const SceneGraph& graph, const SurfaceNode& node) const;

 protected:
  bool DoCheckNode(const SceneGraph& graph, const SurfaceNode& node) const override {
    return FindHandle(graph, node).has_value();
  }

 private:
  enum class Direction { kAny, kVertical, kHorizontal };
  std::vector<FoundHandle> ByDepth(const SceneGraph& graph, const SurfaceNode& node, bool first_only) const;
  std::vector<FoundHandle> ByColour(const SceneGraph& graph, const SurfaceNode& node, bool first_only) const;

  bool by_colour_ = false;
  std::pair<double, double> offset_, length_;
  int min_points_ = 1;
  double max_width_, margin_;
  double min_contrast_ = 0.08;
  Direction direction_ = Direction::kAny;
};

}  // namespace seeksim::detector::graph
