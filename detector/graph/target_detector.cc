#include "detector/graph/target_detector.h"

#include <algorithm>
#include <filesystem>

#include "sim/check.h"

namespace seeksim::detector::graph {

TargetDetector TargetDetector::Load(const std::string& templates, const std::string& order_file) {
  TargetTemplates target = TargetTemplates::Load(TemplatePath(templates));
  std::vector<int> order = order_file.empty() ? FileOrder(target) : LoadOrder(order_file, target).order;
  return TargetDetector(std::move(target), std::move(order));
}

TargetDetector::TargetDetector(TargetTemplates target, std::vector<int> order)
    : target_(std::move(target)), order_(std::move(order)) {
  if (order_.empty()) order_ = FileOrder(target_);
}

std::vector<std::string> TargetDetector::DropConstraints(const std::string& type) {
  std::vector<std::string> dropped;
  std::vector<int> new_index(target_.constraints.size(), -1);
  std::vector<TemplateConstraint> kept;
  for (size_t f = 0; f < target_.constraints.size(); ++f) {
    if (target_.constraints[f].constraint->type() == type) {
      dropped.push_back(target_.constraints[f].name);
    } else {
      new_index[f] = static_cast<int>(kept.size());
      kept.push_back(std::move(target_.constraints[f]));
    }
  }
  target_.constraints = std::move(kept);
  std::vector<int> order;
  for (int f : order_) {
    if (new_index[f] >= 0) order.push_back(new_index[f]);
  }
  order_ = std::move(order);
  return dropped;
}

GraphDetections TargetDetector::Detect(const SceneGraph& graph, const std::vector<int>& order) const {
  GraphDetections d;
  d.target = target_.target;
  d.match = MatchTemplates(target_, graph, order);
  if (d.target == "handle_drawer") {
    d.drawers = DescribeDrawers(target_, graph, d.match);
    for (const DrawerDetection& x : d.drawers) d.matched_nodes.insert(d.matched_nodes.end(), {x.top, x.front});
  } else if (d.target == "pointing_hand") {
    d.pointing = DescribePointing(target_, graph, d.match);
    for (const PointingDetection& x : d.pointing) d.matched_nodes.insert(d.matched_nodes.end(), {x.arm, x.hand});
  } else {
    // Other targets are described by their matched surfaces alone: matches sharing a surface are one object.
    std::vector<int> group(graph.size(), -1);
    for (const TemplateMatch& m : d.match.matches) {
      int into = -1;
      for (int s : m.scene_nodes) {
        if (group[s] >= 0 && into < 0) into = group[s];
      }
      if (into < 0) {
        into = static_cast<int>(d.objects.size());
        d.objects.emplace_back();
      }
      for (int s : m.scene_nodes) {
        if (group[s] >= 0 && group[s] != into) {  // joins two objects: move the other's nodes in
          const int other = group[s];
          for (int t : d.objects[other]) group[t] = into;
          d.objects[into].insert(d.objects[into].end(), d.objects[other].begin(), d.objects[other].end());
          d.objects[other].clear();
        }
        if (group[s] != into) {
          group[s] = into;
          d.objects[into].push_back(s);
        }
      }
    }
    d.objects.erase(std::remove_if(d.objects.begin(), d.objects.end(), [](const std::vector<int>& o) { return o.empty(); }),
                    d.objects.end());
    for (std::vector<int>& o : d.objects) std::sort(o.begin(), o.end());
    for (int s = 0; s < graph.size(); ++s) {
      if (d.match.candidates[s] != 0) d.matched_nodes.push_back(s);
    }
  }
  std::sort(d.matched_nodes.begin(), d.matched_nodes.end());
  d.matched_nodes.erase(std::unique(d.matched_nodes.begin(), d.matched_nodes.end()), d.matched_nodes.end());
  return d;
}

}  // namespace seeksim::detector::graph
