#include "planner/region_search.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "sim/check.h"

namespace seeksim::planner {

SearchResult SearchPolicy::Run(RegionAnalyzer& analyzer, const SearchOptions& options) {
  SearchEpisode episode = Start(analyzer, options);
  while (!episode.done()) episode.Act(Choose(episode));
  return episode.result();
}

SearchEpisode SearchPolicy::Start(RegionAnalyzer& analyzer, const SearchOptions& options) const {
  return SearchEpisode(analyzer, options);
}

std::size_t LikeliestOpen(const std::vector<Region>& open) {
  SEEKSIM_THROW_UNLESS(!open.empty(), "LikeliestOpen: no region is open");
  auto lower = [](const Region& a, const Region& b) {
    return a.probability != b.probability ? a.probability < b.probability : a.id > b.id;  // FIFO among equals
  };
  return static_cast<std::size_t>(std::max_element(open.begin(), open.end(), lower) - open.begin());
}

namespace {

class BestFirstSearch final : public SearchPolicy {
 public:
  std::string name() const override { return "best-first"; }
  SearchAction Choose(const SearchEpisode& episode) override { return SearchAction::Look(LikeliestOpen(episode.open())); }
};

// Lawnmower and random: every finest region, in an order, FOUND at max_prob.
class LawnmowerSearch final : public SearchPolicy {
 public:
  std::string name() const override { return "lawnmower"; }
  SearchEpisode Start(RegionAnalyzer& analyzer, const SearchOptions& o) const override {
    return SearchEpisode(analyzer, o, SearchEpisode::Layout::kFinest, FinestRegions(o));
  }
  SearchAction Choose(const SearchEpisode&) override { return SearchAction::Look(0); }
};

class RandomSearch final : public SearchPolicy {
 public:
  std::string name() const override { return "random"; }
  SearchEpisode Start(RegionAnalyzer& analyzer, const SearchOptions& o) const override {
    std::vector<Region> regions = FinestRegions(o);
    std::mt19937_64 rng(o.seed);
    std::shuffle(regions.begin(), regions.end(), rng);
    return SearchEpisode(analyzer, o, SearchEpisode::Layout::kFinest, std::move(regions));
  }
  SearchAction Choose(const SearchEpisode&) override { return SearchAction::Look(0); }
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
