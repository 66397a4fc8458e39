#include "planner/next_view.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace seeksim::planner {
namespace graph = detector::graph;

int MaxNextViewEyes(const NextViewOptions& o) { return 4 * (1 + static_cast<int>(o.turns_deg.size())); }

std::optional<NextView> PlanNextView(const graph::TargetTemplates& target, const graph::SceneGraph& g,
                                     const Eigen::Vector3d& eye_B, const NextViewOptions& o) {
  NextView best;
  size_t best_pixels = 0;
  for (int s = 0; s < g.size(); ++s) {
    const size_t pixels = g.node(s, 0).pixels.size();
    for (int v = 0; v < static_cast<int>(target.node_ids.size()); ++v) {
      int checked = 0, passed = 0;
      for (const graph::TemplateConstraint& c : target.constraints) {
        if (c.is_edge() || c.node != v) continue;
        ++checked;
        passed += c.constraint->Check(g, s);
      }
      if (checked == 0) continue;
      const double score = static_cast<double>(passed) / checked;
      if (score < o.min_score) continue;
      if (score > best.score || (score == best.score && pixels > best_pixels)) {
        best.surface = s, best.template_node = v, best.score = score, best_pixels = pixels;
      }
    }
  }
  if (best.surface < 0) return std::nullopt;
  const graph::SurfaceNode& n = g.node(best.surface, graph::feature::kExtents);
  best.look_B = n.centroid_B;
  // The current eye about the surface: horizontal direction and distance.
  Eigen::Vector3d away = eye_B - n.centroid_B;
  away.z() = 0;
  const double distance = away.norm();
  if (distance < 1e-6) return std::nullopt;  // straight above it: no horizontal direction to turn
  away /= distance;
  // No part of the surface nearer than the sensor's minimum range (with 5 cm to spare).
  const double nearest = o.min_range + 0.5 * std::hypot(n.extent1, n.extent2) + 0.05;
  auto eyes_along = [&](const Eigen::Vector3d& direction) {
    for (double up : {0.0, o.raise}) {
      const double height = eye_B.z() + up - n.centroid_B.z();
      // At the current distance when its centre is beyond the minimum range, then far enough for all of it.
      for (double reach : {o.min_range + 0.05, nearest}) {
        const double across = std::max(distance, std::sqrt(std::max(0.0, reach * reach - height * height)));
        const Eigen::Vector3d eye = n.centroid_B + across * direction + Eigen::Vector3d(0, 0, height);
        if (best.eyes_B.empty() || (best.eyes_B.back() - eye).norm() > 0.02) best.eyes_B.push_back(eye);
      }
    }
  };
  Eigen::Vector3d normal(n.normal_B.x(), n.normal_B.y(), 0);
  if (normal.norm() > std::cos(45 * M_PI / 180)) {  // upright: it has a front to be seen head-on from
    normal.normalize();
    if (std::acos(std::clamp(normal.dot(away), -1.0, 1.0)) > o.oblique_deg * M_PI / 180) eyes_along(normal);
  }
  for (double turn : o.turns_deg) eyes_along(Eigen::AngleAxisd(turn * M_PI / 180, Eigen::Vector3d::UnitZ()) * away);
  return best;
}

}  // namespace seeksim::planner
