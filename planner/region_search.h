#pragma once
// Seed 001's search for a known object over workspace regions, and the
// baselines, behind one interface.
//
// Best-first (Algorithms 1 and 2): the initial rows x cols split enters a
// priority queue with prior / #splits; the head region is looked at; the
// analyzer's evidence and the region's prior give its posterior p (Eq. 5):
//   FOUND   p >= max_prob      -> approach the estimate (refining it), one view
//                                 framing a region of each level below the
//                                 FOUND one about the estimate, down to
//                                 MAXDEPTH (at least one: MAXDEPTH is as close
//                                 as the camera comes, the paper's reliable
//                                 limit, so it trades snapshots for accuracy):
//                                 the approach views' evidence updates p and
//                                 it is judged again (the second look): still
//                                 >= max_prob, the search stops FOUND; below
//                                 min_prob, the region is rejected on
//                                 approach; in between it is LIKELY (below
//                                 MAXDEPTH split, at MAXDEPTH a best found)
//   REJECT  p <  min_prob      -> the region is dropped (reject: region), or
//                                 the search ends "absent" (reject: search,
//                                 Algorithm 1 read literally)
//   LIKELY  otherwise          -> split into 4 with margins, each child tagged
//                                 with the posterior of its part of the image
//   at MAXDEPTH: UNKNOWN, and the best such p is kept (bestFound); with
//   found_at_max_depth (default) a p >= max_prob there also stops the search.
// Queue empty: the best found at MAXDEPTH if its p >= best_found_min_prob,
// else absent. Algorithm 1 returns bestFound whatever its p (0 here); the
// default 0.5 declares the object only where it is likelier there than not,
// since a best found far below MaxProbValue was most often a look-alike.
// The region prior (region_prior): `paper` uses prior / #splits for the
// initial regions and, for a child's part of its parent's image, the parent's
// posterior; `fixed` uses `prior` for every region and part.
// Lawnmower: every region of the finest level in boustrophedon order.
// Random: the finest regions in a seeded random order. Both score each region
// with the workspace prior `prior`.
// Every policy stops on a snapshot budget or simulated time, and says which.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/region.h"
#include "planner/region_analyzer.h"
#include "planner/search_options.h"

namespace seeksim::planner {

enum class SearchStatus { kFound, kBestFound, kAbsent, kBudgetExhausted };
const char* SearchStatusName(SearchStatus status);

enum class RegionOutcome { kFound, kRejected, kLikely, kUnknown, kUnreachable };
const char* RegionOutcomeName(RegionOutcome outcome);

struct SearchStep {
  Region region;
  RegionOutcome outcome = RegionOutcome::kUnknown;
  double probability = 0;
  std::string message;
  std::optional<detector::fusion::SensorScores> scores;  // the sensors' scores of the look, when it was taken
};

struct SearchResult {
  SearchStatus status = SearchStatus::kAbsent;
  std::string message;
  double probability = 0;
  std::optional<detector::fusion::BoxEstimate> location;
  std::vector<SearchStep> steps;   // regions looked at, in order
  int snapshots = 0;               // including the refinement
  int refine_snapshots = 0;
  int rejected_on_approach = 0;    // FOUND hypotheses the approach views did not confirm (rejected or likely again)
  int lost_views = 0;              // looks whose frame was lost or whose detection failed
  double time_s = 0;               // simulated
  double travel_m = 0;
  bool declared_present() const { return status == SearchStatus::kFound || status == SearchStatus::kBestFound; }
};

class SearchPolicy {
 public:
  virtual ~SearchPolicy() = default;
  // Validates the options, then runs the policy against the analyzer.
  SearchResult Run(RegionAnalyzer& analyzer, const SearchOptions& options);
  virtual std::string name() const = 0;

 protected:
  virtual SearchResult DoRun(RegionAnalyzer& analyzer, const SearchOptions& options) = 0;
};

std::unique_ptr<SearchPolicy> MakeSearchPolicy(const std::string& name);  // best-first | lawnmower | random
std::vector<std::string> SearchPolicyNames();

// The regions an approach to `at` after a FOUND in `found` frames: one of each level below it, the
// size of a child, centred on `at`, down to max_depth; one level below `found` when it is at max_depth.
std::vector<Region> ApproachRegions(const Region& found, const Eigen::Vector2d& at, const SearchOptions& options);

// The finest-level regions (depth = max_depth) in boustrophedon order.
std::vector<Region> FinestRegions(const SearchOptions& options);

}  // namespace seeksim::planner
