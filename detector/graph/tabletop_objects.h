#pragma once
// Tabletop perception for the interaction's world model (seed 000 section
// VII.A): the table is the scene graph's largest surface facing up; the
// objects on it are the Euclidean clusters (PCL) of the points that stand
// above its plane, inside its outline.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "detector/graph/scene_graph.h"

namespace seeksim::detector::graph {

struct TabletopOptions {
  double max_tilt_deg = 10;        // of the table's normal from +z
  double min_height = 0.012;       // m above the plane: lower points are the table (noise)
  double max_height = 0.45;        // m
  double margin = 0.0;             // m, grown around the table's extents
  double cluster_tolerance = 0.02; // m between neighbouring points of one object
  int min_points = 25;             // of the scene graph's (downsampled) points per object
  void Validate() const;
};

struct TabletopObject {
  Eigen::Vector3d centre_B = Eigen::Vector3d::Zero();  // of the box from the table up to the highest point
  Eigen::Vector3d size = Eigen::Vector3d::Zero();      // axis-aligned in the base frame, m
  int points = 0;
};

// The largest surface whose normal is within max_tilt_deg of +z; empty when none is.
std::optional<int> FindTable(const SceneGraph& graph, const TabletopOptions& options = {});

// The clusters of the graph's points above `table`'s plane and inside its extents, largest first.
std::vector<TabletopObject> FindTabletopObjects(const SceneGraph& graph, int table, const TabletopOptions& options = {});

}  // namespace seeksim::detector::graph
