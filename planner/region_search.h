#pragma once
// Seed 001's search for a known object over workspace regions, and the
// baselines, behind one interface.
//
// Best-first (Algorithms 1 and 2): the initial rows x cols split enters a
// priority queue with prior / #splits; the head region (the likeliest, the
// first opened among equals) is looked at and judged by the rules of
// search_episode.h (FOUND and the approach, REJECT, LIKELY and the split,
// UNKNOWN at MAXDEPTH with the best kept). Queue empty: the best found at
// MAXDEPTH if its p >= best_found_min_prob, else absent. Algorithm 1 returns
// bestFound whatever its p (0 here); the default 0.5 declares the object only
// where it is likelier there than not, since a best found far below
// MaxProbValue was most often a look-alike.
// The region prior (region_prior): `paper` uses prior / #splits for the
// initial regions and, for a child's part of its parent's image, the parent's
// posterior; `fixed` uses `prior` for every region and part.
// Lawnmower: every region of the finest level in boustrophedon order.
// Random: the finest regions in a seeded random order. Both score each region
// with the workspace prior `prior`.
// Every policy stops on a snapshot budget or simulated time, and says which.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/region.h"
#include "planner/region_analyzer.h"
#include "planner/search_episode.h"
#include "planner/search_options.h"

namespace seeksim::planner {

// A policy chooses the next action of a search episode (search_episode.h holds the rules every policy
// shares: the judgement of each look, the approach, the split, the budgets).
class SearchPolicy {
 public:
  virtual ~SearchPolicy() = default;
  // Validates the options, then runs the policy against the analyzer: its episode (Start), then its
  // actions (Choose) until the episode ends.
  SearchResult Run(RegionAnalyzer& analyzer, const SearchOptions& options);
  virtual std::string name() const = 0;
  // The episode this policy searches: the quadtree (the default), or the finest regions in an order.
  virtual SearchEpisode Start(RegionAnalyzer& analyzer, const SearchOptions& options) const;
  // The next action in `episode`, which has not ended and has an open region.
  virtual SearchAction Choose(const SearchEpisode& episode) = 0;
};

// Best-first's choice: the open region with the highest priority, the first opened among equals.
std::size_t LikeliestOpen(const std::vector<Region>& open);

// A policy over the quadtree whose choice is `choose`'s (a Python callable, a test's script).
class FunctionPolicy final : public SearchPolicy {
 public:
  FunctionPolicy(std::string name, std::function<SearchAction(const SearchEpisode&)> choose)
      : name_(std::move(name)), choose_(std::move(choose)) {}
  std::string name() const override { return name_; }
  SearchAction Choose(const SearchEpisode& episode) override { return choose_(episode); }

 private:
  std::string name_;
  std::function<SearchAction(const SearchEpisode&)> choose_;
};

std::unique_ptr<SearchPolicy> MakeSearchPolicy(const std::string& name);  // best-first | lawnmower | random
std::vector<std::string> SearchPolicyNames();

// The regions an approach to `at` after a FOUND in `found` frames: one of each level below it, the
// size of a child, centred on `at`, down to max_depth; one level below `found` when it is at max_depth.
std::vector<Region> ApproachRegions(const Region& found, const Eigen::Vector2d& at, const SearchOptions& options);

// The finest-level regions (depth = max_depth) in boustrophedon order.
std::vector<Region> FinestRegions(const SearchOptions& options);

}  // namespace seeksim::planner
