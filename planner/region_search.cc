#include "planner/region_search.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <random>

#include "sim/check.h"

namespace seeksim::planner {

void SearchOptions::Validate() const {
  SEEKSIM_THROW_UNLESS(initial_splits >= 1 && initial_splits <= 8, "initial_splits = " << initial_splits << " must be in [1, 8]");
  SEEKSIM_THROW_UNLESS(max_depth >= 1 && max_depth <= 6, "MAXDEPTH = " << max_depth << " must be in [1, 6]");
  SEEKSIM_THROW_UNLESS(std::isfinite(min_prob) && std::isfinite(max_prob) && 0 <= min_prob && min_prob < max_prob &&
                           max_prob <= 1,
                       "MinProbValue = " << min_prob << ", MaxProbValue = " << max_prob
                                         << " must satisfy 0 <= MinProbValue < MaxProbValue <= 1");
  SEEKSIM_THROW_UNLESS(prior > 0 && prior <= 1, "prior = " << prior << " must be in (0, 1]");
  SEEKSIM_THROW_UNLESS(margin >= 0 && margin < 1, "margin = " << margin << " must be in [0, 1)");
  SEEKSIM_THROW_UNLESS(view_retries >= 0 && view_retries <= 10, "view_retries = " << view_retries << " must be in [0, 10]");
  SEEKSIM_THROW_UNLESS(max_snapshots >= 1, "max_snapshots = " << max_snapshots << " must be >= 1");
  SEEKSIM_THROW_UNLESS(max_time_s > 0, "max_time_s = " << max_time_s << " must be > 0");
  SEEKSIM_THROW_UNLESS(workspace.side > 0, "workspace side = " << workspace.side << " must be > 0");
}

const char* SearchStatusName(SearchStatus s) {
  switch (s) {
    case SearchStatus::kFound: return "found";
    case SearchStatus::kBestFound: return "best_found";
    case SearchStatus::kAbsent: return "absent";
    case SearchStatus::kBudgetExhausted: return "budget_exhausted";
  }
  return "?";
}

const char* RegionOutcomeName(RegionOutcome o) {
  switch (o) {
    case RegionOutcome::kFound: return "FOUND";
    case RegionOutcome::kRejected: return "REJECT";
    case RegionOutcome::kLikely: return "LIKELY";
    case RegionOutcome::kUnknown: return "UNKNOWN";
    case RegionOutcome::kUnreachable: return "UNREACHABLE";
  }
  return "?";
}

SearchResult SearchPolicy::Run(RegionAnalyzer& analyzer, const SearchOptions& options) {
  options.Validate();
  return DoRun(analyzer, options);
}

namespace {

// Shared bookkeeping: budgets, steps, refinement.
class Ledger {
 public:
  Ledger(RegionAnalyzer& analyzer, const SearchOptions& o) : analyzer_(analyzer), o_(o) {}
  bool OverBudget() {
    if (result_.snapshots >= o_.max_snapshots) {
      result_.message = "snapshot budget of " + std::to_string(o_.max_snapshots) + " used";
      return true;
    }
    if (result_.time_s >= o_.max_time_s) {
      result_.message = "simulated-time budget of " + std::to_string(o_.max_time_s) + " s used";
      return true;
    }
    return false;
  }
  RegionAnalysis Look(Region& region, const std::vector<Region>& children) {
    region.id = next_id_++;
    RegionAnalysis a;
    for (int attempt = 0; attempt <= o_.view_retries; ++attempt) {
      a = analyzer_.Analyze(region, children);
      result_.time_s += a.time_s;
      result_.travel_m += a.travel_m;
      // A lost frame was taken all the same.
      if (a.captured || a.lost) ++result_.snapshots;
      result_.lost_views += a.lost;
      if (!a.lost) break;
      if (attempt > 0) a.message += " (look " + std::to_string(attempt + 1) + ")";
    }
    return a;
  }
  void Record(const Region& r, RegionOutcome outcome, double p, std::string message = "") {
    result_.steps.push_back({r, outcome, p, std::move(message)});
  }
  SearchResult Finish(SearchStatus status, double p, std::optional<detector::fusion::BoxEstimate> location) {
    result_.status = status;
    result_.probability = p;
    if (status == SearchStatus::kFound && location) {
      int extra = 0;
      location = analyzer_.Refine(*location, &extra);
      result_.refine_snapshots = extra;
      result_.snapshots += extra;
    }
    result_.location = location;
    if (result_.message.empty()) result_.message = SearchStatusName(status);
    return result_;
  }
  int next_id() const { return next_id_; }

 private:
  RegionAnalyzer& analyzer_;
  const SearchOptions& o_;
  SearchResult result_;
  int next_id_ = 0;
};

class BestFirstSearch final : public SearchPolicy {
 public:
  std::string name() const override { return "best-first"; }

 protected:
  SearchResult DoRun(RegionAnalyzer& analyzer, const SearchOptions& o) override {
    Ledger ledger(analyzer, o);
    auto lower = [](const Region& a, const Region& b) {
      return a.probability != b.probability ? a.probability < b.probability : a.id > b.id;  // FIFO among equals
    };
    std::priority_queue<Region, std::vector<Region>, decltype(lower)> queue(lower);
    int order = 0;
    for (Region r : InitialSplit(o.workspace, o.initial_splits, o.prior)) {
      r.id = -(++order);  // provisional ids keep the initial order among equal priors
      queue.push(r);
    }
    double best_p = -1;
    std::optional<detector::fusion::BoxEstimate> best_location;
    while (!queue.empty()) {
      if (ledger.OverBudget()) return ledger.Finish(SearchStatus::kBudgetExhausted, std::max(best_p, 0.0), best_location);
      Region region = queue.top();
      queue.pop();
      const bool deepest = region.depth >= o.max_depth;
      std::vector<Region> children = deepest ? std::vector<Region>{} : Split(region, o.margin);
      const RegionAnalysis a = ledger.Look(region, children);
      if (!a.captured) {
        ledger.Record(region, RegionOutcome::kUnreachable, 0, a.message);
        continue;
      }
      const double p = a.probability;
      if (deepest) {
        if (o.found_at_max_depth && p >= o.max_prob && a.location) {
          ledger.Record(region, RegionOutcome::kFound, p);
          return ledger.Finish(SearchStatus::kFound, p, a.location);
        }
        ledger.Record(region, RegionOutcome::kUnknown, p);
        if (p > best_p && a.location) best_p = p, best_location = a.location;
        continue;
      }
      if (p >= o.max_prob && a.location) {
        ledger.Record(region, RegionOutcome::kFound, p);
        return ledger.Finish(SearchStatus::kFound, p, a.location);
      }
      if (p < o.min_prob) {
        ledger.Record(region, RegionOutcome::kRejected, p);
        continue;
      }
      ledger.Record(region, RegionOutcome::kLikely, p);
      for (size_t i = 0; i < children.size(); ++i) {
        children[i].probability = a.child_probabilities.at(i);
        children[i].parent = region.id;
        children[i].id = 1000000 + ledger.next_id() * 4 + static_cast<int>(i);
        queue.push(children[i]);
      }
    }
    if (best_location && best_p >= o.min_prob) return ledger.Finish(SearchStatus::kBestFound, best_p, best_location);
    return ledger.Finish(SearchStatus::kAbsent, std::max(best_p, 0.0), std::nullopt);
  }
};

// Lawnmower and random: every finest region, in some order, FOUND at max_prob.
class ExhaustiveSearch : public SearchPolicy {
 protected:
  virtual std::vector<Region> Order(const SearchOptions& o) const = 0;
  SearchResult DoRun(RegionAnalyzer& analyzer, const SearchOptions& o) override {
    Ledger ledger(analyzer, o);
    double best_p = -1;
    std::optional<detector::fusion::BoxEstimate> best_location;
    for (Region region : Order(o)) {
      if (ledger.OverBudget()) return ledger.Finish(SearchStatus::kBudgetExhausted, std::max(best_p, 0.0), best_location);
      const RegionAnalysis a = ledger.Look(region, {});
      if (!a.captured) {
        ledger.Record(region, RegionOutcome::kUnreachable, 0, a.message);
        continue;
      }
      if (a.probability >= o.max_prob && a.location) {
        ledger.Record(region, RegionOutcome::kFound, a.probability);
        return ledger.Finish(SearchStatus::kFound, a.probability, a.location);
      }
      ledger.Record(region, a.probability < o.min_prob ? RegionOutcome::kRejected : RegionOutcome::kUnknown, a.probability);
      if (a.probability > best_p && a.location) best_p = a.probability, best_location = a.location;
    }
    if (best_location && best_p >= o.min_prob) return ledger.Finish(SearchStatus::kBestFound, best_p, best_location);
    return ledger.Finish(SearchStatus::kAbsent, std::max(best_p, 0.0), std::nullopt);
  }
};

class LawnmowerSearch final : public ExhaustiveSearch {
 public:
  std::string name() const override { return "lawnmower"; }

 protected:
  std::vector<Region> Order(const SearchOptions& o) const override { return FinestRegions(o); }
};

class RandomSearch final : public ExhaustiveSearch {
 public:
  std::string name() const override { return "random"; }

 protected:
  std::vector<Region> Order(const SearchOptions& o) const override {
    std::vector<Region> regions = FinestRegions(o);
    std::mt19937_64 rng(o.seed);
    std::shuffle(regions.begin(), regions.end(), rng);
    return regions;
  }
};

}  // namespace

std::vector<Region> FinestRegions(const SearchOptions& o) {
  // The finest level of the quadtree without margins, rows in alternating direction.
  const int n = o.initial_splits << (o.max_depth - 1);
  Workspace w = o.workspace;
  std::vector<Region> grid = InitialSplit(w, n, 1.0);
  const double margin_half = grid.front().half * (1 + o.margin);
  std::vector<Region> ordered;
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < n; ++k) {
      const int j = (i % 2 == 0) ? k : n - 1 - k;
      Region r = grid[i * n + j];
      r.half = margin_half;
      r.depth = o.max_depth;
      r.probability = o.prior / (n * n);
      ordered.push_back(r);
    }
  }
  return ordered;
}

std::unique_ptr<SearchPolicy> MakeSearchPolicy(const std::string& name) {
  if (name == "best-first") return std::make_unique<BestFirstSearch>();
  if (name == "lawnmower") return std::make_unique<LawnmowerSearch>();
  if (name == "random") return std::make_unique<RandomSearch>();
  SEEKSIM_THROW("--policy '" << name << "' is not a search policy (use best-first, lawnmower or random)");
}

std::vector<std::string> SearchPolicyNames() { return {"best-first", "lawnmower", "random"}; }

}  // namespace seeksim::planner
