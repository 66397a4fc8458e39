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
    : target_(std::move(target)), order_(std::move(order)) {}

GraphDetections TargetDetector::Detect(const SceneGraph& graph) const {
  GraphDetections d;
  d.target = target_.target;
  d.match = MatchTemplates(target_, graph, order_);
  if (d.target == "handle_drawer") {
    d.drawers = DescribeDrawers(target_, graph, d.match);
    for (const DrawerDetection& x : d.drawers) d.matched_nodes.insert(d.matched_nodes.end(), {x.top, x.front});
  } else if (d.target == "pointing_hand") {
    d.pointing = DescribePointing(target_, graph, d.match);
    for (const PointingDetection& x : d.pointing) d.matched_nodes.insert(d.matched_nodes.end(), {x.arm, x.hand});
  } else {
    // Other targets are described by their matched surfaces alone.
    for (int s = 0; s < graph.size(); ++s) {
      if (d.match.candidates[s] != 0) d.matched_nodes.push_back(s);
    }
  }
  std::sort(d.matched_nodes.begin(), d.matched_nodes.end());
  d.matched_nodes.erase(std::unique(d.matched_nodes.begin(), d.matched_nodes.end()), d.matched_nodes.end());
  return d;
}

}  // namespace seeksim::detector::graph
