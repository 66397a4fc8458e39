#include "scenarios/trials/target_scoring.h"

#include <algorithm>
#include <cmath>

namespace seeksim::scenarios {
namespace {

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / M_PI;
}

}  // namespace

void ScoreFrame(const detector::graph::GraphDetections& d, const TargetTruth& truth, TargetScore& q) {
  bool hit = false;
  // Each detection: its position, its direction, and the truth it is scored against.
  auto score_one = [&](const Eigen::Vector3d& position, const Eigen::Vector3d& truth_position,
                       const Eigen::Vector3d& direction, const Eigen::Vector3d& truth_direction) {
    const double e = truth.present ? (position - truth_position).norm() : INFINITY;
    if (e > kHitDistance || hit) {
      ++q.fp;
      return false;
    }
    hit = true;
    q.position_mm.push_back(1000 * e);
    q.angle_deg.push_back(AngleDeg(direction, truth_direction));
    return true;
  };
  for (const detector::graph::DrawerDetection& x : d.drawers) {
    if (!score_one(x.X_BD.translation(), truth.drawer.top_centre_B, x.front_normal_B, truth.drawer.front_normal_B)) continue;
    if (x.handle_B) {
      double nearest = INFINITY;
      for (const auto& h : truth.drawer.handles_B) nearest = std::min(nearest, (*x.handle_B - h).norm());
      q.handle_mm.push_back(1000 * nearest);
    }
  }
  for (const detector::graph::PointingDetection& x : d.pointing) {
    score_one(x.fingertip_B, truth.pointing.fingertip_B, x.direction_B, truth.pointing.direction_B);
  }
  // Any other target: an object is the target when at least half of its surfaces lie on it.
  for (const std::vector<int>& object : d.objects) {
    int on = 0;
    for (int n : object) on += std::find(truth.target_nodes.begin(), truth.target_nodes.end(), n) != truth.target_nodes.end();
    if (!truth.present || hit || 2 * on < static_cast<int>(object.size())) {
      ++q.fp;
    } else {
      hit = true;
    }
  }
  q.tp += hit;
  if (truth.present && !hit) ++q.fn;
}

}  // namespace seeksim::scenarios
