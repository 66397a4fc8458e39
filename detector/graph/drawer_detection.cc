#include "detector/graph/drawer_detection.h"

#include <map>

#include "detector/graph/has_handle.h"

namespace seeksim::detector::graph {

std::vector<DrawerDetection> DescribeDrawers(const TargetTemplates& target, const SceneGraph& graph,
                                             const MatchResult& match) {
  const int top_node = target.node_index("top"), front_node = target.node_index("front");
  const HasHandleConstraint* handle = nullptr;
  for (const TemplateConstraint& c : target.constraints) {
    if (c.node == front_node) {
      if (auto* h = dynamic_cast<const HasHandleConstraint*>(c.constraint.get())) handle = h;
    }
  }
  std::map<int, DrawerDetection> by_top;
  for (const TemplateMatch& m : match.matches) {
    const TemplateGraph& tg = target.templates[m.template_index];
    DrawerDetection d;
    for (size_t k = 0; k < tg.nodes.size(); ++k) {
      if (tg.nodes[k] == top_node) d.top = m.scene_nodes[k];
      if (tg.nodes[k] == front_node) d.front = m.scene_nodes[k];
    }
    if (d.top < 0 || d.front < 0) continue;
    const SurfaceNode& top = graph.node(d.top);
    const SurfaceNode& front = graph.node(d.front);
    auto existing = by_top.find(d.top);
    if (existing != by_top.end() && graph.node(existing->second.front).centroid_B.z() >= front.centroid_B.z()) continue;
    const Eigen::Vector3d z = top.normal_B.normalized();
    Eigen::Vector3d x = -(front.normal_B - front.normal_B.dot(z) * z);
    x.normalize();
    d.X_BD.linear().col(0) = x;
    d.X_BD.linear().col(1) = z.cross(x);
    d.X_BD.linear().col(2) = z;
    d.X_BD.translation() = top.centre_B;
    d.front_normal_B = front.normal_B;
    if (handle) d.handle_B = handle->FindHandle(graph, front);
    by_top[d.top] = d;
  }
  std::vector<DrawerDetection> out;
  for (auto& [top, d] : by_top) out.push_back(d);
  return out;
}

}  // namespace seeksim::detector::graph
