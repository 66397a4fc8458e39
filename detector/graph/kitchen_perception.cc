#include "detector/graph/kitchen_perception.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace seeksim::detector::graph {

std::optional<PerceivedTable> PerceiveTable(const SceneGraph& g, const TabletopOptions& options) {
  const std::optional<int> t = FindTable(g, options);
  if (!t) return std::nullopt;
  const SurfaceNode& n = g.node(*t);
  const Eigen::Vector3d half = 0.5 * (n.axis1_B.cwiseAbs() * n.extent1 + n.axis2_B.cwiseAbs() * n.extent2);
  PerceivedTable table;
  table.node = *t;
  table.plane_point_B = n.centre_B;
  table.plane_normal_B = n.normal_B.z() >= 0 ? n.normal_B : Eigen::Vector3d(-n.normal_B);
  table.slab = {n.centre_B - Eigen::Vector3d(0, 0, 0.02), 2 * half + Eigen::Vector3d(0, 0, 0.04)};
  return table;
}

std::optional<PerceivedBox> PerceiveFrontedBox(const SceneGraph& g, const TargetDetector& front, double depth) {
  const GraphDetections d = front.Detect(g);
  std::optional<int> best;
  for (int id : d.matched_nodes) {
    if (!best || g.node(id, 0).pixels.size() > g.node(*best, 0).pixels.size()) best = id;
  }
  if (!best) return std::nullopt;
  const SurfaceNode& n = g.node(*best);
  const bool first_is_vertical = std::abs(n.axis1_B.z()) > std::abs(n.axis2_B.z());
  const double height = first_is_vertical ? n.extent1 : n.extent2, width = first_is_vertical ? n.extent2 : n.extent1;
  const Eigen::Vector3d outward = n.normal_B;  // towards the camera
  const bool faces_x = std::abs(outward.x()) > std::abs(outward.y());
  return PerceivedBox{n.centre_B - 0.5 * depth * outward,
                      faces_x ? Eigen::Vector3d(depth, width, height) : Eigen::Vector3d(width, depth, height)};
}

namespace {
// A size whatever the object's turn about the vertical: (longer horizontal, shorter horizontal, height).
Eigen::Vector3d TurnFree(const Eigen::Vector3d& size) {
  return {std::max(size.x(), size.y()), std::min(size.x(), size.y()), size.z()};
}
}  // namespace

std::vector<std::optional<size_t>> RecognizeBySize(const std::vector<TabletopObject>& clusters,
                                                   const std::vector<Eigen::Vector3d>& known_sizes, double tolerance) {
  auto distance = [](const TabletopObject& c, const Eigen::Vector3d& nominal) { return (TurnFree(c.size) - TurnFree(nominal)).norm(); };
  std::vector<std::optional<size_t>> match;
  std::set<size_t> used;
  for (const Eigen::Vector3d& nominal : known_sizes) {
    std::optional<size_t> best;
    for (size_t c = 0; c < clusters.size(); ++c) {
      if (used.count(c)) continue;
      if (!best || distance(clusters[c], nominal) < distance(clusters[*best], nominal)) best = c;
    }
    if (best && distance(clusters[*best], nominal) < tolerance) {
      used.insert(*best);
      match.push_back(best);
    } else {
      match.push_back(std::nullopt);
    }
  }
  return match;
}

}  // namespace seeksim::detector::graph
