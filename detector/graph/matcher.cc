#include "detector/graph/matcher.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>

#include "sim/check.h"

namespace seeksim::detector::graph {

void CheckStats::Resize(size_t n) {
  checks.assign(n, 0);
  rejections.assign(n, 0);
  evaluations.assign(n, 0);
  seconds.assign(n, 0.0);
  total_seconds = 0;
}

void CheckStats::Add(const CheckStats& o) {
  if (checks.size() < o.checks.size()) {
    checks.resize(o.checks.size(), 0);
    rejections.resize(o.checks.size(), 0);
    evaluations.resize(o.checks.size(), 0);
    seconds.resize(o.checks.size(), 0.0);
  }
  for (size_t i = 0; i < o.checks.size(); ++i) {
    checks[i] += o.checks[i];
    rejections[i] += o.rejections[i];
    evaluations[i] += o.evaluations[i];
    seconds[i] += o.seconds[i];
  }
  total_seconds += o.total_seconds;
}

std::vector<int> FileOrder(const TargetTemplates& target) {
  std::vector<int> order(target.constraints.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  return order;
}

void RunChecks(const TargetTemplates& target, int n, const std::vector<int>& order, const NodeCheck& node_check,
               const EdgeCheck& edge_check, std::vector<std::uint32_t>& candidates, CheckStats& stats) {
  const int nf = static_cast<int>(target.constraints.size());
  SEEKSIM_THROW_UNLESS(target.node_ids.size() <= 32, "MatchTemplates: more than 32 template nodes");
  {
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    SEEKSIM_THROW_UNLESS(sorted == FileOrder(target), "MatchTemplates: order is not a permutation of the " << nf << " constraints");
  }
  stats.Resize(nf);
  const std::uint32_t all = target.node_ids.size() == 32 ? 0xffffffffu : ((1u << target.node_ids.size()) - 1);
  candidates.assign(n, all);
  auto counted = [&](int f, bool ok) {  // one candidate tested
    ++stats.checks[f];
    if (!ok) ++stats.rejections[f];
    return ok;
  };
  std::vector<signed char> pair;  // -1 unknown, 0 false, 1 true (for the current edge constraint)
  for (int f : order) {
    const TemplateConstraint& c = target.constraints[f];
    if (!c.is_edge()) {
      const std::uint32_t bit = 1u << c.node;
      for (int s = 0; s < n; ++s) {
        if (!(candidates[s] & bit)) continue;
        ++stats.evaluations[f];
        if (!counted(f, node_check(f, s))) candidates[s] &= ~bit;
      }
      continue;
    }
    pair.assign(static_cast<size_t>(n) * n, -1);
    auto edge_result = [&](int s, int t) {
      signed char& cell = pair[s * n + t];
      if (cell < 0) {
        ++stats.evaluations[f];
        cell = edge_check(f, s, t) ? 1 : 0;
      }
      return cell == 1;
    };
    const std::uint32_t bit_a = 1u << c.edge_a, bit_b = 1u << c.edge_b;
    // R(F) = {a, b}: s keeps a if some t holding b passes F(s, t); t keeps b likewise.
    for (int role = 0; role < 2; ++role) {
      const std::uint32_t mine = role == 0 ? bit_a : bit_b, other = role == 0 ? bit_b : bit_a;
      for (int s = 0; s < n; ++s) {
        if (!(candidates[s] & mine)) continue;
        bool supported = false;
        for (int t = 0; t < n && !supported; ++t) {
          if (t == s || !(candidates[t] & other)) continue;
          supported = role == 0 ? edge_result(s, t) : edge_result(t, s);
        }
        if (!counted(f, supported)) candidates[s] &= ~mine;
      }
    }
  }
}

MatchResult MatchTemplates(const TargetTemplates& target, const SceneGraph& graph, const std::vector<int>& order) {
  using Clock = std::chrono::steady_clock;
  const int n = graph.size();
  const int nf = static_cast<int>(target.constraints.size());
  MatchResult r;
  // One clock around lines 2-15, the feature work the checks trigger included; no timer per check.
  const auto start = Clock::now();
  RunChecks(
      target, n, order, [&](int f, int s) { return target.constraints[f].constraint->Check(graph, s); },
      [&](int f, int s, int t) { return target.constraints[f].constraint->Check(graph, s, t); }, r.candidates, r.stats);
  r.stats.total_seconds = std::chrono::duration<double>(Clock::now() - start).count();

  // Line 16: subgraphs forming a template (distinct scene nodes, every edge constraint true).
  for (size_t g = 0; g < target.templates.size(); ++g) {
    const TemplateGraph& tg = target.templates[g];
    std::vector<int> assign(tg.nodes.size(), -1);
    std::function<void(size_t)> extend = [&](size_t k) {
      if (k == tg.nodes.size()) {
        r.matches.push_back({static_cast<int>(g), assign});
        return;
      }
      for (int s = 0; s < n; ++s) {
        if (!(r.candidates[s] & (1u << tg.nodes[k]))) continue;
        if (std::find(assign.begin(), assign.begin() + k, s) != assign.begin() + k) continue;
        assign[k] = s;
        bool ok = true;
        for (size_t j = 0; j < k && ok; ++j) {
          for (int f = 0; f < nf && ok; ++f) {
            const TemplateConstraint& c = target.constraints[f];
            if (!c.is_edge()) continue;
            if (c.edge_a == tg.nodes[j] && c.edge_b == tg.nodes[k]) ok = target.constraints[f].constraint->Check(graph, assign[j], s);
            if (c.edge_a == tg.nodes[k] && c.edge_b == tg.nodes[j]) ok = target.constraints[f].constraint->Check(graph, s, assign[j]);
          }
        }
        if (ok) extend(k + 1);
      }
      assign[k] = -1;
    };
    extend(0);
  }
  return r;
}

}  // namespace seeksim::detector::graph
