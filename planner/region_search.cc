#include "planner/region_search.h"

#include <chrono>

#include <algorithm>
#include <cmath>
#include <queue>
#include <random>

#include "sim/check.h"

namespace seeksim::planner {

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

// Shared bookkeeping: budgets (checked before every look: retries and approach views included),
// steps, refinement.
class Ledger {
 public:
  Ledger(RegionAnalyzer& analyzer, const SearchOptions& o)
      : analyzer_(analyzer), o_(o), start_(std::chrono::steady_clock::now()) {}
  bool OverBudget() {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (o_.max_wall_s > 0 && wall >= o_.max_wall_s) {
      result_.message = "wall-clock budget of " + std::to_string(o_.max_wall_s) + " s used";
      return true;
    }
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
  RegionAnalysis Look(Region& region, const detector::fusion::Settle& settle) {
    region.id = next_id_++;
    RegionAnalysis a;
    for (int attempt = 0; attempt <= o_.view_retries; ++attempt) {
      if (attempt > 0 && OverBudget()) break;  // no budget for another look: the search ends at its next step
      a = analyzer_.Analyze(region, settle);
      result_.time_s += a.time_s;
      result_.travel_m += a.travel_m;
      // A lost frame was taken all the same.
      if (a.captured || a.lost) ++result_.snapshots;
      result_.lost_views += a.lost;
      if (!a.lost) break;
      if (attempt > 0) a.message += " (look " + std::to_string(attempt + 1) + ")";
    }
    last_scores_ = a.scores;
    return a;
  }
  void Record(const Region& r, RegionOutcome outcome, double p, std::string message = "") {
    result_.steps.push_back({r, outcome, p, std::move(message), last_scores_});
  }
  // A FOUND at posterior p: approach and refine. The approach views' evidence gives the posterior
  // again, judged as a look is: at or above max_prob FOUND (recorded), below min_prob rejected on
  // approach (recorded), otherwise LIKELY again (the caller records it and splits, or at MAXDEPTH
  // keeps it as a best found). Over budget: UNKNOWN (recorded).
  struct Confirmation {
    RegionOutcome outcome = RegionOutcome::kUnknown;
    double p = 0;
    std::optional<detector::fusion::BoxEstimate> estimate;
    std::string message;
  };
  Confirmation Confirm(const Region& region, double p, const detector::fusion::BoxEstimate& location) {
    if (OverBudget()) {
      Record(region, RegionOutcome::kUnknown, p, "FOUND with no budget left to approach");
      return {RegionOutcome::kUnknown, p, std::nullopt, ""};
    }
    const Refinement r = analyzer_.Refine(location, ApproachRegions(region, location.centre_B.head<2>(), o_),
                                          o_.max_snapshots - result_.snapshots, {p, o_.min_prob, o_.max_prob});
    result_.refine_snapshots += r.snapshots;
    result_.snapshots += r.snapshots;
    result_.time_s += r.time_s;
    result_.travel_m += r.travel_m;
    const double confirmed = r.evidence.Posterior(p);
    if (confirmed >= o_.max_prob && r.estimate) {
      Record(region, RegionOutcome::kFound, confirmed);
      return {RegionOutcome::kFound, confirmed, r.estimate, ""};
    }
    ++result_.rejected_on_approach;
    const std::string message = "not confirmed on approach (FOUND at " + std::to_string(p) + ")";
    if (confirmed < o_.min_prob || !r.estimate) {
      Record(region, RegionOutcome::kRejected, confirmed, message);
      return {RegionOutcome::kRejected, confirmed, std::nullopt, message};
    }
    return {RegionOutcome::kLikely, confirmed, r.estimate, message};
  }
  SearchResult Finish(SearchStatus status, double p, std::optional<detector::fusion::BoxEstimate> location) {
    result_.status = status;
    result_.probability = p;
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
  std::optional<detector::fusion::SensorScores> last_scores_;  // of the latest look, for its record
  std::chrono::steady_clock::time_point start_;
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
    const bool paper = o.region_prior == SearchOptions::RegionPrior::kPaper;
    for (Region r : InitialSplit(o.workspace, o.initial_rows, o.initial_cols, o.prior)) {
      r.id = -1000 + (++order);  // provisional ids keep the initial order among equal priors (FIFO)
      queue.push(r);
    }
    double best_p = -1;
    std::optional<detector::fusion::BoxEstimate> best_location;
    while (!queue.empty()) {
      if (ledger.OverBudget()) return ledger.Finish(SearchStatus::kBudgetExhausted, std::max(best_p, 0.0), best_location);
      Region region = queue.top();
      queue.pop();
      const bool deepest = region.depth >= o.max_depth;
      const double prior = paper ? region.probability : o.prior;
      // What this look settles: below MAXDEPTH a rejection under min_prob, at MAXDEPTH no best found
      // under best_found_min_prob (nor a FOUND, where one may be declared there). Never a FOUND: the
      // approach starts from the look's posterior, so its value, not only its side of max_prob,
      // decides what follows.
      const double deepest_below = std::min(o.best_found_min_prob, o.found_at_max_depth ? o.max_prob : 1.0);
      const detector::fusion::Settle settle{prior, deepest ? deepest_below : o.min_prob, 2.0};
      const RegionAnalysis a = ledger.Look(region, settle);
      if (!a.captured) {
        ledger.Record(region, RegionOutcome::kUnreachable, 0, a.message);
        continue;
      }
      double p = a.evidence.Posterior(prior);
      std::optional<detector::fusion::BoxEstimate> location = a.location;
      std::string message;
      if ((!deepest || o.found_at_max_depth) && p >= o.max_prob && a.location) {
        const auto c = ledger.Confirm(region, p, *a.location);
        if (c.outcome == RegionOutcome::kFound) return ledger.Finish(SearchStatus::kFound, c.p, c.estimate);
        if (c.outcome != RegionOutcome::kLikely) continue;
        p = c.p, location = c.estimate, message = c.message;  // likely still: judged as a LIKELY look
      }
      if (deepest) {
        ledger.Record(region, RegionOutcome::kUnknown, p, message);
        if (p > best_p && location) best_p = p, best_location = location;
        continue;
      }
      if (p < o.min_prob) {
        ledger.Record(region, RegionOutcome::kRejected, p);
        if (o.reject == SearchOptions::Reject::kSearch) return ledger.Finish(SearchStatus::kAbsent, p, std::nullopt);
        continue;
      }
      ledger.Record(region, RegionOutcome::kLikely, p, message);
      std::vector<Region> children = Split(region, o.margin);
      const std::vector<detector::fusion::Evidence> child_evidence = analyzer.ChildEvidence(children);
      SEEKSIM_THROW_UNLESS(child_evidence.size() == children.size(), "analyzer '" << analyzer.name() << "' gave "
                                                                                  << child_evidence.size() << " child evidences for "
                                                                                  << children.size() << " children");
      for (size_t i = 0; i < children.size(); ++i) {
        children[i].probability = child_evidence[i].Posterior(paper ? p : o.prior);
        children[i].parent = region.id;
        children[i].id = 1000000 + ledger.next_id() * 4 + static_cast<int>(i);
        queue.push(children[i]);
      }
    }
    if (best_location && best_p >= o.best_found_min_prob) return ledger.Finish(SearchStatus::kBestFound, best_p, best_location);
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
      // What the look settles: REJECT under min_prob and no best found under best_found_min_prob (never a
      // FOUND, whose posterior the approach starts from).
      const RegionAnalysis a = ledger.Look(region, {o.prior, std::min(o.min_prob, o.best_found_min_prob), 2.0});
      if (!a.captured) {
        ledger.Record(region, RegionOutcome::kUnreachable, 0, a.message);
        continue;
      }
      double p = a.evidence.Posterior(o.prior);
      std::optional<detector::fusion::BoxEstimate> location = a.location;
      std::string message;
      if (p >= o.max_prob && a.location) {
        const auto c = ledger.Confirm(region, p, *a.location);
        if (c.outcome == RegionOutcome::kFound) return ledger.Finish(SearchStatus::kFound, c.p, c.estimate);
        if (c.outcome != RegionOutcome::kLikely) continue;
        p = c.p, location = c.estimate, message = c.message;
      }
      ledger.Record(region, p < o.min_prob ? RegionOutcome::kRejected : RegionOutcome::kUnknown, p, message);
      if (p > best_p && location) best_p = p, best_location = location;
    }
    if (best_location && best_p >= o.best_found_min_prob) return ledger.Finish(SearchStatus::kBestFound, best_p, best_location);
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

std::vector<Region> ApproachRegions(const Region& found, const Eigen::Vector2d& at, const SearchOptions& o) {
  std::vector<Region> chain;
  Region r = found;
  do {
    const Region parent = r;
    r = Split(parent, o.margin).front();
    r.centre = at;
    r.parent = parent.id;
    chain.push_back(r);
  } while (r.depth < o.max_depth);
  return chain;
}

std::vector<Region> FinestRegions(const SearchOptions& o) {
  // The finest level of the quadtree without margins, rows in alternating direction.
  const int rows = o.initial_rows << (o.max_depth - 1), cols = o.initial_cols << (o.max_depth - 1);
  std::vector<Region> grid = InitialSplit(o.workspace, rows, cols, 1.0);
  const Eigen::Vector2d margin_half = grid.front().half * (1 + o.margin);
  std::vector<Region> ordered;
  for (int i = 0; i < cols; ++i) {
    for (int k = 0; k < rows; ++k) {
      const int j = (i % 2 == 0) ? k : rows - 1 - k;
      Region r = grid[i * rows + j];
      r.half = margin_half;
      r.depth = o.max_depth;
      r.probability = o.prior / (rows * cols);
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
