#include "detector/graph/pointing_detection.h"

#include <algorithm>
#include <map>

namespace seeksim::detector::graph {

PointingDetection DescribePointingPair(const SceneGraph& graph, int arm_index, int hand_index) {
  const SurfaceNode& arm = graph.node(arm_index);
  const SurfaceNode& hand = graph.node(hand_index);
  PointingDetection d;
  d.arm = arm_index;
  d.hand = hand_index;
  d.direction_B = arm.axis1_B.normalized();
  if ((hand.centre_B - arm.centre_B).dot(d.direction_B) < 0) d.direction_B = -d.direction_B;
  d.arm_gap = (hand.centre_B - arm.centre_B).dot(d.direction_B) - arm.extent1 / 2;
  // The furthest points along the direction, averaged over the last 4 mm so
  // one noisy point does not decide.
  double furthest = -INFINITY;
  for (const Eigen::Vector3d& p : hand.points_B) furthest = std::max(furthest, p.dot(d.direction_B));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const Eigen::Vector3d& p : hand.points_B) {
    if (p.dot(d.direction_B) >= furthest - 0.004) sum += p, ++n;
  }
  d.fingertip_B = n > 0 ? Eigen::Vector3d(sum / n) : hand.centre_B;
  return d;
}

std::vector<PointingDetection> DescribePointing(const TargetTemplates& target, const SceneGraph& graph,
                                                const MatchResult& match) {
  const int arm_node = target.node_index("arm"), hand_node = target.node_index("hand");
  std::map<int, PointingDetection> by_hand;
  for (const TemplateMatch& m : match.matches) {
    const TemplateGraph& tg = target.templates[m.template_index];
    int arm = -1, hand = -1;
    for (size_t k = 0; k < tg.nodes.size(); ++k) {
      if (tg.nodes[k] == arm_node) arm = m.scene_nodes[k];
      if (tg.nodes[k] == hand_node) hand = m.scene_nodes[k];
    }
    if (arm < 0 || hand < 0) continue;
    const PointingDetection d = DescribePointingPair(graph, arm, hand);
    auto existing = by_hand.find(hand);
    if (existing != by_hand.end() && std::abs(existing->second.arm_gap) <= std::abs(d.arm_gap)) continue;
    by_hand[hand] = d;
  }
  std::vector<PointingDetection> out;
  for (auto& [hand, d] : by_hand) out.push_back(d);
  return out;
}

}  // namespace seeksim::detector::graph
