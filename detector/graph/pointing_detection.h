#pragma once
// What a pointing_hand match says (seed 000 VII.B): the pointing direction is
// the arm's first principal component, turned from the arm towards the hand;
// the fingertip is where the hand's points reach furthest along it; the
// pointing ray starts at the fingertip.

#include <Eigen/Geometry>
#include <vector>

#include "detector/graph/matcher.h"

namespace seeksim::detector::graph {

struct PointingDetection {
  int arm = -1, hand = -1;                              // scene nodes
  Eigen::Vector3d direction_B = Eigen::Vector3d::Zero();  // unit, arm -> hand
  Eigen::Vector3d fingertip_B = Eigen::Vector3d::Zero();
  double arm_gap = 0;   // m, hand centre beyond the arm's end (chooses the arm when several match)
};

// One detection per hand surface, with its nearest matched arm.
std::vector<PointingDetection> DescribePointing(const TargetTemplates& target, const SceneGraph& graph,
                                                const MatchResult& match);

// The arm direction and fingertip for given arm and hand surfaces.
PointingDetection DescribePointingPair(const SceneGraph& graph, int arm, int hand);

}  // namespace seeksim::detector::graph
