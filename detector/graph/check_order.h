#pragma once
// Constraint-checking orders (seed 000 section V and VI.E) and the policies
// that learn them: random, sampling (best of N random orders on training
// data), greedy (Algorithm 2) and optimal (exhaustive), behind one interface.
//
// Learning replays Algorithm 1 (RunChecks) on recorded outcomes: every
// constraint is evaluated once on every scene node (and pair) of every
// training frame, and each check is timed, so replays cost no geometry and
// costs are measured, not guessed. A check's cost depends on its surface (a
// table's contour is longer than a hand's) and on what was checked before:
// the scene graph computes a surface's features (plane, extents, contour, a
// pair's adjacency) for the first check that reads them, and later checks
// reuse them. So each feature's time on each surface is recorded apart from
// the checks' own, and a replay charges a check its own time plus the
// features it is the first to read, as the graph would. An order's cost is
// the sum of those charges plus the matcher's measured per-check overhead;
// c(F) for Algorithm 2 is the mean charge of the checks F gets after the
// prefix (conditional on the earlier checks passing).

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <memory>
#include <string>
#include <vector>

#include "detector/graph/matcher.h"

namespace seeksim::detector::graph {

struct RecordedFrame {
  int n = 0;                                    // scene nodes
  std::vector<std::vector<signed char>> node;   // [f][s]: outcome of node constraint f (empty for edge constraints)
  std::vector<std::vector<signed char>> edge;   // [f][s * n + t]: outcome of edge constraint f
  std::vector<std::vector<float>> node_seconds; // [f][s]: time of that check, its features computed
  std::vector<std::vector<float>> edge_seconds; // [f][s * n + t]
  // The features' times (empty: free). [s][k]: feature 1 << k of surface s, its dependencies computed.
  std::vector<std::array<float, feature::kCount>> feature_seconds;
  std::vector<float> adjacency_seconds;         // [s * n + t], s < t: the pair's adjacency, planes and bands computed
  std::vector<signed char> may_touch;           // [s * n + t], s < t: SceneGraph::MayTouch (else no bands are needed)
};

struct OrderTrainingSet {
  std::vector<RecordedFrame> frames;
  std::vector<double> cost;                     // c(F) over every recorded check, seconds (for reports)
  double overhead_seconds = 0;                  // the matcher's own time per evaluation (loop, dispatch)
  // Evaluates and times every constraint on every node / pair of each graph.
  static OrderTrainingSet Record(const TargetTemplates& target, const std::vector<const SceneGraph*>& graphs);
};

struct ReplayResult {
  CheckStats stats;                             // summed over frames; seconds = recorded times of the checks made
  double modelled_seconds = 0;                  // sum of those times + checks x overhead
};
ReplayResult Replay(const TargetTemplates& target, const OrderTrainingSet& data, const std::vector<int>& order);

struct LearnedOrder {
  std::string policy;
  std::vector<int> order;
  int runs = 0;                                 // sequence-checking runs (replays over the training set) used
  double training_seconds = 0;                  // modelled cost of the order on the training set
  std::uint64_t seed = 0;
};

class CheckOrderPolicy {
 public:
  virtual ~CheckOrderPolicy() = default;
  LearnedOrder Learn(const TargetTemplates& target, const OrderTrainingSet& data, std::uint64_t seed) const;
  virtual std::string name() const = 0;

 protected:
  virtual LearnedOrder DoLearn(const TargetTemplates& target, const OrderTrainingSet& data, std::uint64_t seed) const = 0;
};

// The most constraints "optimal" enumerates every permutation of (9! replays); a target with more has none.
constexpr size_t kOptimalMaxConstraints = 9;

// A registered policy by name: "random", "sampling" (samples = 300), "greedy", "optimal"; throws
// listing them on any other.
std::unique_ptr<CheckOrderPolicy> MakeCheckOrderPolicy(const std::string& name, int samples = 300);
// The registered policies' names, in order (random, sampling, greedy, optimal).
std::vector<std::string> CheckOrderPolicyNames();

// Orders on disk: {"schema_version", "target", "policy", "seed", "runs", "order": [constraint names]}.
// `provenance` (what the order was learned from: dataset, seed, revision), when given, is stored under
// "provenance" and ignored by LoadOrder.
void SaveOrder(const LearnedOrder& order, const TargetTemplates& target, const std::string& path,
               const nlohmann::json& provenance = nullptr);
LearnedOrder LoadOrder(const std::string& path, const TargetTemplates& target);
// The same from the file's text; `source` names it in errors.
LearnedOrder ParseOrder(const std::string& json_text, const std::string& source, const TargetTemplates& target);

}  // namespace seeksim::detector::graph
