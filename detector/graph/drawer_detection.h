#pragma once
// What a handle_drawer match says about the drawer (seed 000 VI.C): the box
// pose, the front surface's normal and the handle's 3D position.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "detector/graph/matcher.h"

namespace seeksim::detector::graph {

struct DrawerDetection {
  int top = -1, front = -1;                   // scene nodes
  // Box frame D: origin at the top surface's centre (middle of its extents), x into the box
  // (against the front normal), z up (the top's normal), y = z × x.
  Eigen::Isometry3d X_BD = Eigen::Isometry3d::Identity();
  Eigen::Vector3d front_normal_B = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> handle_B;    // handle centroid on the matched front
};

// One detection per top surface (of its matches, the front nearest the top).
std::vector<DrawerDetection> DescribeDrawers(const TargetTemplates& target, const SceneGraph& graph,
                                             const MatchResult& match);

}  // namespace seeksim::detector::graph
