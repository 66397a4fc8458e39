#pragma once
// The geometry of seed 000's pointing interaction (section VII.B): a ray from
// the fingertip along the arm's direction selects the world-model object
// closest to it within a distance threshold, and, while an object is being
// dragged, meets the tabletop plane at the target location.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "planner/world_model.h"

namespace seeksim::planner {

struct PointingRay {
  Eigen::Vector3d origin_B = Eigen::Vector3d::Zero();     // the fingertip
  Eigen::Vector3d direction_B = Eigen::Vector3d::UnitX(); // unit
  // Throws seeksim::Error on non-finite values or a zero direction; returns the ray with a unit direction.
  static PointingRay Make(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction);
};

// Distance from a point to the ray; points behind the origin are as far as the origin is.
double DistanceToRay(const PointingRay& ray, const Eigen::Vector3d& p);

// Index of the movable object whose centre is closest to the ray, within max_distance and ahead of
// the fingertip; empty when none is.
std::optional<int> SelectObject(const PointingRay& ray, const std::vector<WorldObject>& objects, double max_distance);

// Where the ray meets the plane through `point` with `normal` (ahead of the origin); empty when the
// ray is parallel to it or points away.
std::optional<Eigen::Vector3d> IntersectPlane(const PointingRay& ray, const Eigen::Vector3d& point,
                                              const Eigen::Vector3d& normal);

}  // namespace seeksim::planner
