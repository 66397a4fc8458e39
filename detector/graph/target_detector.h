#pragma once
// A seed 000 target detector: a target's template graphs, the constraint
// checking order it uses (learned and loaded from JSON, or the file order),
// and what its matches say (drawers: box pose and handle; pointing hands:
// fingertip and arm direction; any other target, e.g. the microwave: the
// surfaces that can play one of its template nodes).

#include <string>
#include <vector>

#include "detector/graph/check_order.h"
#include "detector/graph/drawer_detection.h"
#include "detector/graph/pointing_detection.h"

namespace seeksim::detector::graph {

// Detections of one target (the other target's list stays empty).
struct GraphDetections {
  std::string target;
  std::vector<DrawerDetection> drawers;
  std::vector<PointingDetection> pointing;
  // Any other target (a microwave, a box): one object per group of template matches that share a
  // scene node, as its scene nodes (ascending).
  std::vector<std::vector<int>> objects;
  std::vector<int> matched_nodes;   // scene nodes in some detection, ascending
  MatchResult match;                // Algorithm 1's U(s) and check statistics
  size_t count() const { return drawers.size() + pointing.size() + objects.size(); }
};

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
