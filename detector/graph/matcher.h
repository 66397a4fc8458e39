#pragma once
// Seed 000 Algorithm 1: match a scene graph to a target's template graphs,
// checking the constraints in a given order only where still needed.
//   U(s) starts as every template node; for each constraint F (in order), for
//   each template node v in R(F) and each scene node s with v in U(s), check
//   F and remove v from U(s) if it fails. A node constraint is checked on s;
//   an edge constraint on (a, b) keeps a for s if some other node t with b in
//   U(t) passes F(s, t) (and keeps b for t symmetrically); every pair result
//   is computed once. Finally the subgraphs that form a template are returned.
// Every check is counted (checks, rejections); the whole is timed by one clock,
// with the scene-graph features the checks compute on demand.

#include <cstdint>
#include <functional>
#include <vector>

#include "detector/graph/scene_graph.h"
#include "detector/graph/template_graph.h"

namespace seeksim::detector::graph {

// Seed 000 section VI.E counts an order's checks as matches between scene and template nodes: a
// node constraint's check tests one candidate (s, v); an edge constraint's check tests whether a
// candidate (s, v) has a partner, which may evaluate several pairs.
struct CheckStats {
  std::vector<long> checks;       // per constraint (index into TargetTemplates::constraints): candidates tested
  std::vector<long> rejections;   // candidates removed
  std::vector<long> evaluations;  // calls of the constraint (node checks, pairs)
  std::vector<double> seconds;    // time spent in its checks (replays of recorded checks only)
  double total_seconds = 0;       // Algorithm 1 lines 2-15, features computed on demand included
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

// Algorithm 1's lines 1-15 over n scene nodes with the checks supplied by the
// caller (the real constraints, or recorded outcomes when learning orders):
// node_check(f, s) and edge_check(f, s, t) are called exactly when Algorithm
// 1 needs them (each edge pair at most once per constraint). Fills U(s) and
// the check and rejection counts.
using NodeCheck = std::function<bool(int f, int s)>;
using EdgeCheck = std::function<bool(int f, int s, int t)>;
void RunChecks(const TargetTemplates& target, int n, const std::vector<int>& order, const NodeCheck& node_check,
               const EdgeCheck& edge_check, std::vector<std::uint32_t>& candidates, CheckStats& stats);

// The identity order 0, 1, ..., |F|-1.
std::vector<int> FileOrder(const TargetTemplates& target);

}  // namespace seeksim::detector::graph
