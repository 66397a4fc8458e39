#pragma once
// Where "up" is in a frame that comes without a robot pose (a captured frame): the large plane whose
// normal best matches the camera's own up direction (-y of the optical frame) is the floor or the
// table, and its normal is up. Planes parallel to it within a few degrees vote together (a table and
// the floor below it), and the lowest of them gives the base frame's origin: the point of that plane
// straight below the camera. The templates' orientation constraints then read the base frame's z as
// up; their location constraints, which need a robot's base, do not apply (target_detector.h).

#include <Eigen/Geometry>
#include <string>

#include "detector/graph/scene_graph.h"

namespace seeksim::detector::graph {

struct UpOptions {
  double min_fraction = 0.03;   // of the frame's valid points, for a group of parallel planes to count
  double max_angle_deg = 60;    // from the camera's up: a steeper plane is a wall, not a floor
  double parallel_deg = 5;      // planes within this of each other vote together
  double min_length = 0.5;      // m: some plane of the group must be this long (a floor or a table,
  double min_width = 0.25;      // not a shoulder or a book) and this wide
  void Validate() const;
};

struct UpEstimate {
  bool from_plane = false;      // false: no plane qualified; the camera is taken to be level
  Eigen::Vector3d up_C = -Eigen::Vector3d::UnitY();  // unit, optical frame
  int plane = -1;               // the graph node of the lowest plane of the chosen group
  double fraction = 0;          // of the valid points, in the chosen group
  double camera_up_angle_deg = 0;  // between up_C and the camera's -y
  double height = 0;            // m, of the camera above the lowest plane of the group
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();  // base z = up, origin on that plane below the camera
  std::string Describe() const;  // one line for people
};

// `graph` must be built in the camera frame (X_BC = identity).
UpEstimate EstimateUp(const SceneGraph& graph, const UpOptions& options = {});

// The base frame with z = `up_C`, its origin `height` below the camera along -up, and x the camera's
// viewing direction projected onto the ground plane, as X_BC.
Eigen::Isometry3d BaseFromUp(const Eigen::Vector3d& up_C, double height);

}  // namespace seeksim::detector::graph
