#pragma once
// What the robot perceives of a kitchen for the pointing interaction's world
// model (seed 000 section VII.A), from scene graphs of its own views, with the
// person out of sight:
//   - the table: the graph's largest surface facing up (tabletop_objects.h),
//     as a thin slab whose top is its plane;
//   - a fronted appliance (the microwave): the largest surface that plays a
//     template's front (a front with a handle), as a box of a given depth
//     behind it;
//   - the objects on the table: Euclidean clusters above it, each recognized as
//     the known object whose size (its model's) it is closest to.
// Everything is in the base frame; lengths in metres.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "detector/graph/scene_graph.h"
#include "detector/graph/tabletop_objects.h"
#include "detector/graph/target_detector.h"

namespace seeksim::detector::graph {

struct PerceivedBox {
  Eigen::Vector3d centre_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // axis-aligned in the base frame
};

struct PerceivedTable {
  int node = -1;                                     // the surface in the graph
  PerceivedBox slab;                                 // 4 cm thick, its top the plane
  Eigen::Vector3d plane_point_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d plane_normal_B = Eigen::Vector3d::UnitZ();  // pointing up
};

// The table of `graph`; empty when no surface faces up.
std::optional<PerceivedTable> PerceiveTable(const SceneGraph& graph, const TabletopOptions& options = {});

// The largest surface that `front` (a template whose matches are fronts) matches, as a box `depth`
// deep behind it; empty when nothing matches.
std::optional<PerceivedBox> PerceiveFrontedBox(const SceneGraph& graph, const TargetDetector& front, double depth);

// For each known size (in order; an upright model's x, y, z), the index of the cluster closest to it in
// size among those not yet taken, when that is within `tolerance` (m, the norm of the size difference,
// whatever the turn about the vertical: the horizontal extents are compared sorted); empty otherwise.
std::vector<std::optional<size_t>> RecognizeBySize(const std::vector<TabletopObject>& clusters,
                                                   const std::vector<Eigen::Vector3d>& known_sizes, double tolerance = 0.08);

}  // namespace seeksim::detector::graph
