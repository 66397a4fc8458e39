#pragma once
// Seed 000 Algorithm 1: match a scene graph to a target's template graphs,
// checking the constraints in a given order only where still needed.
//   U(s) starts as every template node; for each constraint F (in order), for
//   each template node v in R(F) and each scene node s with v in U(s), check
//   F and remove v from U(s) if it fails. A node constraint is checked on s;
//   an edge constraint on (a, b) keeps a for s if some other node t with b in
//   U(t) passes F(s, t) (and keeps b for t symmetrically); every pair result
//   is computed once. Finally the subgraphs that form a template are returned.
// Every check is instrumented: count, rejections, time.

#include <cstdint>
#include <vector>

#include "detector/graph/scene_graph.h"
#include "detector/graph/template_graph.h"

namespace seeksim::detector::graph {

struct CheckStats {
  std::vector<long> checks;       // per constraint (index into TargetTemplates::constraints)
  std::vector<long> rejections;   // checks that returned false
  std::vector<double> seconds;    // time spent in its checks
  double total_seconds = 0;       // Algorithm 1 lines 2-15
  void Resize(size_t n);
  void Add(const CheckStats& other);
};

struct TemplateMatch {
  int template_index = -1;
  std::vector<int> scene_nodes;   // one per node of the template, in its order
};

struct MatchResult {
  std::vector<std::uint32_t> candidates;  // U(s) as a bit set over template nodes
  std::vector<TemplateMatch> matches;
  CheckStats stats;
};

// Checks F in `order` (a permutation of constraint indices). Throws if order
// is not a permutation, or the target has more than 32 template nodes.
MatchResult MatchTemplates(const TargetTemplates& target, const SceneGraph& graph, const std::vector<int>& order);

// The identity order 0, 1, ..., |F|-1.
std::vector<int> FileOrder(const TargetTemplates& target);

}  // namespace seeksim::detector::graph
