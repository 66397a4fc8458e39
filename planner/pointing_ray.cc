#include "planner/pointing_ray.h"

#include <cmath>

#include "sim/check.h"

namespace seeksim::planner {

PointingRay PointingRay::Make(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  SEEKSIM_THROW_UNLESS(origin.allFinite(), "pointing ray: origin (" << origin.transpose() << ") is not finite");
  SEEKSIM_THROW_UNLESS(direction.allFinite() && direction.norm() > 1e-9,
                       "pointing ray: direction (" << direction.transpose() << ") is not a finite non-zero vector");
  return PointingRay{origin, direction.normalized()};
}

double DistanceToRay(const PointingRay& ray, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = p - ray.origin_B;
  const double along = d.dot(ray.direction_B);
  return along <= 0 ? d.norm() : (d - along * ray.direction_B).norm();
}

std::optional<int> SelectObject(const PointingRay& ray, const std::vector<WorldObject>& objects, double max_distance) {
  SEEKSIM_THROW_UNLESS(max_distance > 0, "pointing selection: max_distance = " << max_distance << " must be > 0");
  std::optional<int> best;
  double best_distance = max_distance;
  for (size_t i = 0; i < objects.size(); ++i) {
    if (!objects[i].movable) continue;
    if ((objects[i].centre_B - ray.origin_B).dot(ray.direction_B) <= 0) continue;  // behind the fingertip
    const double d = DistanceToRay(ray, objects[i].centre_B);
    if (d <= best_distance) best_distance = d, best = static_cast<int>(i);
  }
  return best;
}

std::optional<Eigen::Vector3d> IntersectPlane(const PointingRay& ray, const Eigen::Vector3d& point,
                                              const Eigen::Vector3d& normal) {
  const double denominator = ray.direction_B.dot(normal);
  if (std::abs(denominator) < 1e-9) return std::nullopt;
  const double t = (point - ray.origin_B).dot(normal) / denominator;
  if (t <= 0) return std::nullopt;
  return Eigen::Vector3d(ray.origin_B + t * ray.direction_B);
}

}  // namespace seeksim::planner
