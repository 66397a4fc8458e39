#pragma once
// A seed 000 target detector: a target's template graphs, the constraint
// checking order it uses (learned and loaded from JSON, or the file order),
// and what its matches say, by the template file's describer
// (target_describer.h: drawers' box pose and handle, pointing hands' fingertip
// and arm direction, or the surfaces of any other target).

#include <string>
#include <vector>

#include "detector/graph/check_order.h"
#include "detector/graph/target_describer.h"

namespace seeksim::detector::graph {

class TargetDetector {
 public:
  // `templates`: a shipped template name (handle_drawer, pointing_hand) or a
  // YAML path; `order_file`: a learned order for it (empty = file order).
  // The constructor's empty `order` is the file order too.
  static TargetDetector Load(const std::string& templates, const std::string& order_file = "");
  TargetDetector(TargetTemplates target, std::vector<int> order);

  GraphDetections Detect(const SceneGraph& graph) const { return Detect(graph, order_); }
  // With another checking order (a permutation of the target's constraints), e.g. to time orders.
  GraphDetections Detect(const SceneGraph& graph, const std::vector<int>& order) const;
  // Removes every constraint of kind `type` (e.g. "location" on a frame without a robot's base frame)
  // and keeps the order of the rest; returns the removed constraints' names.
  std::vector<std::string> DropConstraints(const std::string& type);
  const TargetTemplates& target() const { return target_; }
  const std::vector<int>& order() const { return order_; }

 private:
  TargetTemplates target_;
  std::vector<int> order_;
};

}  // namespace seeksim::detector::graph
