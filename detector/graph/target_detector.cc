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
  FindTargetDescriber(target_.describer).Describe(target_, graph, d);
  std::sort(d.matched_nodes.begin(), d.matched_nodes.end());
  d.matched_nodes.erase(std::unique(d.matched_nodes.begin(), d.matched_nodes.end()), d.matched_nodes.end());
  return d;
}

}  // namespace seeksim::detector::graph
