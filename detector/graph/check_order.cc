#include "detector/graph/check_order.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <fstream>
#include <sstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>

#include "sim/check.h"
#include "sim/stopwatch.h"
#include "sim/files.h"
#include "sim/json_fields.h"

namespace seeksim::detector::graph {

namespace {

using Clock = std::chrono::steady_clock;
using sim::SecondsSince;

// The features' times on a graph that has forgotten them, in dependency order, then every pair's adjacency.
void RecordFeatures(const SceneGraph& g, RecordedFrame& frame) {
  const int n = g.size();
  g.ForgetFeatures();
  frame.feature_seconds.assign(n, {});
  for (int s = 0; s < n; ++s) {
    for (int k = 0; k < feature::kCount; ++k) {
      const auto t0 = Clock::now();
      g.node(s, 1u << k);
      frame.feature_seconds[s][k] = SecondsSince(t0);
    }
  }
  frame.adjacency_seconds.assign(static_cast<size_t>(n) * n, 0.0f);
  frame.may_touch.assign(static_cast<size_t>(n) * n, 0);
  for (int s = 0; s < n; ++s) {
    for (int t = s + 1; t < n; ++t) {
      frame.may_touch[s * n + t] = g.MayTouch(s, t);
      const auto t0 = Clock::now();
      g.edge(s, t);
      frame.adjacency_seconds[s * n + t] = SecondsSince(t0);
    }
  }
}

// What the scene graph would compute, and what it costs, as a replay's checks read features.
class FeatureLedger {
 public:
  explicit FeatureLedger(const RecordedFrame& frame)
      : frame_(frame), have_(frame.n, 0u), measured_(static_cast<size_t>(frame.n) * frame.n, 0) {}
  // The time of the features of s in `wanted` not yet computed; they are computed now.
  double Node(int s, unsigned wanted) {
    const unsigned missing = feature::WithDependencies(wanted) & ~have_[s];
    have_[s] |= missing;
    if (frame_.feature_seconds.empty()) return 0;
    double seconds = 0;
    for (int k = 0; k < feature::kCount; ++k) {
      if (missing & (1u << k)) seconds += frame_.feature_seconds[s][k];
    }
    return seconds;
  }
  double Adjacency(int s, int t) {
    const int n = frame_.n, lo = std::min(s, t), hi = std::max(s, t);
    if (measured_[lo * n + hi]) return 0;
    measured_[lo * n + hi] = 1;
    if (frame_.adjacency_seconds.empty()) return 0;
    const unsigned needs = frame_.may_touch[lo * n + hi] ? feature::kPlane | feature::kBand : feature::kCentroid;
    return Node(s, needs) + Node(t, needs) + frame_.adjacency_seconds[lo * n + hi];
  }

 private:
  const RecordedFrame& frame_;
  std::vector<unsigned> have_;
  std::vector<signed char> measured_;
};

}  // namespace

OrderTrainingSet OrderTrainingSet::Record(const TargetTemplates& target, const std::vector<const SceneGraph*>& graphs) {
  const int nf = static_cast<int>(target.constraints.size());
  auto timed = [](float& seconds, const std::function<bool()>& check) {
    const auto t0 = Clock::now();
    const bool ok = check();
    seconds = SecondsSince(t0);
    return ok;
  };
  OrderTrainingSet set;
  std::vector<double> seconds(nf, 0.0);
  std::vector<long> checks(nf, 0);
  for (const SceneGraph* g : graphs) {
    RecordedFrame frame;
    const int n = frame.n = g->size();
    RecordFeatures(*g, frame);  // leaves every feature computed: the checks below are timed alone
    frame.node.resize(nf);
    frame.edge.resize(nf);
    frame.node_seconds.resize(nf);
    frame.edge_seconds.resize(nf);
    for (int f = 0; f < nf; ++f) {
      const TemplateConstraint& c = target.constraints[f];
      if (!c.is_edge()) {
        frame.node[f].resize(n);
        frame.node_seconds[f].resize(n);
        for (int s = 0; s < n; ++s) {
          frame.node[f][s] = timed(frame.node_seconds[f][s], [&] { return c.constraint->Check(*g, s); });
          seconds[f] += frame.node_seconds[f][s];
        }
        checks[f] += n;
      } else {
        frame.edge[f].assign(static_cast<size_t>(n) * n, 0);
        frame.edge_seconds[f].assign(static_cast<size_t>(n) * n, 0.0f);
        for (int s = 0; s < n; ++s) {
          for (int t = 0; t < n; ++t) {
            if (s == t) continue;
            frame.edge[f][s * n + t] = timed(frame.edge_seconds[f][s * n + t], [&] { return c.constraint->Check(*g, s, t); });
            seconds[f] += frame.edge_seconds[f][s * n + t];
          }
        }
        checks[f] += static_cast<long>(n) * (n - 1);
      }
    }
    g->ForgetFeatures();
    set.frames.push_back(std::move(frame));
  }
  set.cost.resize(nf);
  for (int f = 0; f < nf; ++f) set.cost[f] = checks[f] > 0 ? seconds[f] / checks[f] : 0.0;
  // The matcher's overhead per evaluation: Algorithm 1 over the recorded outcomes, with no geometry, in file order.
  long overhead_checks = 0;
  const auto t0 = Clock::now();
  std::vector<std::uint32_t> candidates;
  for (const RecordedFrame& frame : set.frames) {
    CheckStats stats;
    RunChecks(
        target, frame.n, FileOrder(target), [&](int f, int s) { return frame.node[f][s] != 0; },
        [&](int f, int s, int t) { return frame.edge[f][s * frame.n + t] != 0; }, candidates, stats);
    for (long c : stats.evaluations) overhead_checks += c;
  }
  set.overhead_seconds = overhead_checks > 0 ? SecondsSince(t0) / overhead_checks : 0;
  return set;
}

ReplayResult Replay(const TargetTemplates& target, const OrderTrainingSet& data, const std::vector<int>& order) {
  ReplayResult r;
  r.stats.Resize(target.constraints.size());
  std::vector<std::uint32_t> candidates;
  std::vector<double> seconds(target.constraints.size(), 0.0);
  for (const RecordedFrame& frame : data.frames) {
    CheckStats stats;
    FeatureLedger ledger(frame);
    RunChecks(
        target, frame.n, order,
        [&](int f, int s) {
          seconds[f] += frame.node_seconds[f][s] + ledger.Node(s, target.constraints[f].constraint->node_features());
          return frame.node[f][s] != 0;
        },
        [&](int f, int s, int t) {
          const Constraint& c = *target.constraints[f].constraint;
          seconds[f] += frame.edge_seconds[f][s * frame.n + t] + ledger.Node(s, c.node_features()) +
                        ledger.Node(t, c.node_features()) + (c.reads_adjacency() ? ledger.Adjacency(s, t) : 0.0);
          return frame.edge[f][s * frame.n + t] != 0;
        },
        candidates, stats);
    r.stats.Add(stats);
  }
  r.stats.seconds = seconds;
  for (size_t f = 0; f < seconds.size(); ++f) {
    r.modelled_seconds += seconds[f] + data.overhead_seconds * r.stats.evaluations[f];
  }
  return r;
}

LearnedOrder CheckOrderPolicy::Learn(const TargetTemplates& target, const OrderTrainingSet& data, std::uint64_t seed) const {
  SEEKSIM_THROW_UNLESS(data.cost.size() == target.constraints.size(),
                       "order learning: the training set was recorded for another template");
  LearnedOrder o = DoLearn(target, data, seed);
  o.policy = name();
  o.seed = seed;
  o.training_seconds = Replay(target, data, o.order).modelled_seconds;
  return o;
}

namespace {

std::vector<int> Identity(size_t n) {
  std::vector<int> v(n);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

class RandomOrder final : public CheckOrderPolicy {
 public:
  std::string name() const override { return "random"; }

 protected:
  LearnedOrder DoLearn(const TargetTemplates& t, const OrderTrainingSet&, std::uint64_t seed) const override {
    LearnedOrder o;
    o.order = Identity(t.constraints.size());
    std::mt19937_64 rng(seed);
    std::shuffle(o.order.begin(), o.order.end(), rng);
    return o;
  }
};

class SamplingOrder final : public CheckOrderPolicy {
 public:
  explicit SamplingOrder(int samples) : samples_(samples) {}
  std::string name() const override { return "sampling"; }

 protected:
  LearnedOrder DoLearn(const TargetTemplates& t, const OrderTrainingSet& data, std::uint64_t seed) const override {
    LearnedOrder best;
    double best_cost = std::numeric_limits<double>::infinity();
    std::mt19937_64 rng(seed);
    std::vector<int> order = Identity(t.constraints.size());
    for (int i = 0; i < samples_; ++i) {
      std::shuffle(order.begin(), order.end(), rng);
      const double cost = Replay(t, data, order).modelled_seconds;
      if (cost < best_cost) best_cost = cost, best.order = order;
    }
    best.runs = samples_;
    return best;
  }

 private:
  int samples_;
};

// Algorithm 2: repeatedly append argmax h(F) = (n_F / N) / c(F), with n_F and
// N counted by replaying the order chosen so far followed by F, i.e. only
// where the earlier constraints passed. N counts the candidates (s, v) F
// tests and n_F those it removes (section VI.E), so an edge constraint's
// check is the search for a partner, however many pairs that evaluates.
class GreedyOrder final : public CheckOrderPolicy {
 public:
  std::string name() const override { return "greedy"; }

 protected:
  LearnedOrder DoLearn(const TargetTemplates& t, const OrderTrainingSet& data, std::uint64_t) const override {
    LearnedOrder o;
    std::vector<int> remaining = Identity(t.constraints.size());
    while (!remaining.empty()) {
      int best = -1;
      double best_h = -1;
      for (int f : remaining) {
        // Replay prefix + F + the rest (in file order, after F): only F's counts are read.
        std::vector<int> order = o.order;
        order.push_back(f);
        for (int g : remaining) {
          if (g != f) order.push_back(g);
        }
        const ReplayResult r = Replay(t, data, order);
        ++o.runs;
        const double N = static_cast<double>(r.stats.checks[f]);
        // c(F): the mean cost of F's checks after the prefix, with the matcher's overhead (per pair
        // evaluated, for an edge constraint), and the features they are the first to read.
        const double c = N == 0 ? 0 : (r.stats.seconds[f] + data.overhead_seconds * r.stats.evaluations[f]) / N;
        // Never needed after the prefix: free, so it goes first.
        const double h = N == 0 ? std::numeric_limits<double>::infinity() : (r.stats.rejections[f] / N) / std::max(c, 1e-12);
        if (h > best_h) best_h = h, best = f;
      }
      o.order.push_back(best);
      remaining.erase(std::find(remaining.begin(), remaining.end(), best));
    }
    return o;
  }
};

class OptimalOrder final : public CheckOrderPolicy {
 public:
  std::string name() const override { return "optimal"; }

 protected:
  LearnedOrder DoLearn(const TargetTemplates& t, const OrderTrainingSet& data, std::uint64_t) const override {
    SEEKSIM_THROW_UNLESS(t.constraints.size() <= kOptimalMaxConstraints,
                         "optimal order: " << t.constraints.size() << " constraints are too many to enumerate (at most "
                                           << kOptimalMaxConstraints << ")");
    LearnedOrder best;
    double best_cost = std::numeric_limits<double>::infinity();
    std::vector<int> order = Identity(t.constraints.size());
    do {
      const double cost = Replay(t, data, order).modelled_seconds;
      ++best.runs;
      if (cost < best_cost) best_cost = cost, best.order = order;
    } while (std::next_permutation(order.begin(), order.end()));
    return best;
  }
};

}  // namespace

namespace {

// Every check-order policy, registered once: its name and how it is made (`samples` is the sampling
// policy's; the others ignore it).
using PolicyFactory = std::unique_ptr<CheckOrderPolicy> (*)(int samples);
const std::vector<std::pair<std::string, PolicyFactory>>& Policies() {
  static const std::vector<std::pair<std::string, PolicyFactory>> policies = {
      {"random", [](int) -> std::unique_ptr<CheckOrderPolicy> { return std::make_unique<RandomOrder>(); }},
      {"sampling", [](int samples) -> std::unique_ptr<CheckOrderPolicy> { return std::make_unique<SamplingOrder>(samples); }},
      {"greedy", [](int) -> std::unique_ptr<CheckOrderPolicy> { return std::make_unique<GreedyOrder>(); }},
      {"optimal", [](int) -> std::unique_ptr<CheckOrderPolicy> { return std::make_unique<OptimalOrder>(); }},
  };
  return policies;
}

}  // namespace

std::vector<std::string> CheckOrderPolicyNames() {
  std::vector<std::string> names;
  for (const auto& [name, make] : Policies()) names.push_back(name);
  return names;
}

std::unique_ptr<CheckOrderPolicy> MakeCheckOrderPolicy(const std::string& name, int samples) {
  SEEKSIM_THROW_UNLESS(samples >= 1, "sampling policy: samples = " << samples << " must be >= 1");
  std::string known;
  for (const auto& [n, make] : Policies()) {
    if (n == name) return make(samples);
    known += (known.empty() ? "" : ", ") + n;
  }
  SEEKSIM_THROW("check-order policy '" << name << "' is not known (" << known << ")");
}

void SaveOrder(const LearnedOrder& o, const TargetTemplates& t, const std::string& path, const nlohmann::json& provenance) {
  nlohmann::json j;
  j["schema_version"] = 1;
  j["target"] = t.target;
  j["policy"] = o.policy;
  j["seed"] = o.seed;
  j["runs"] = o.runs;
  j["training_seconds"] = o.training_seconds;
  for (int f : o.order) j["order"].push_back(t.constraints[f].name);
  if (!provenance.is_null()) j["provenance"] = provenance;
  sim::WriteTextAtomically(j.dump(2) + "\n", path);
}

LearnedOrder LoadOrder(const std::string& path, const TargetTemplates& t) {
  return ParseOrder(sim::ReadTextFile(path, "order file"), path, t);
}

LearnedOrder ParseOrder(const std::string& json_text, const std::string& path, const TargetTemplates& t) {
  const nlohmann::json j = json::Parse(json_text, path);
  json::CheckKeys(j, {"schema_version", "target", "policy", "seed", "runs", "training_seconds", "order", "provenance"}, path);
  SEEKSIM_THROW_UNLESS(!j.contains("policy") || j["policy"].is_string(), path << ": field 'policy' must be a string");
  const std::string target = json::String(j, "target", path);
  SEEKSIM_THROW_UNLESS(target == t.target, path << ": field 'target' = '" << target << "' is not '" << t.target << "'");
  SEEKSIM_THROW_UNLESS(j.contains("order") && j["order"].is_array(), path << ": field 'order' is missing");
  LearnedOrder o;
  o.policy = j.value("policy", "");
  o.seed = j.contains("seed") ? json::Seed(j, "seed", path) : 0;
  o.runs = j.contains("runs") ? static_cast<int>(json::IntegerIn(j, "runs", 0, 1 << 30, path)) : 0;
  for (const nlohmann::json& name : j["order"]) {
    int index = -1;
    for (size_t f = 0; f < t.constraints.size(); ++f) {
      if (name.is_string() && t.constraints[f].name == name.get<std::string>()) index = static_cast<int>(f);
    }
    SEEKSIM_THROW_UNLESS(index >= 0, path << ": field 'order' names unknown constraint " << name);
    o.order.push_back(index);
  }
  std::vector<int> sorted = o.order;
  std::sort(sorted.begin(), sorted.end());
  SEEKSIM_THROW_UNLESS(sorted == Identity(t.constraints.size()),
                       path << ": field 'order' must name each of the " << t.constraints.size() << " constraints once");
  return o;
}

}  // namespace seeksim::detector::graph
