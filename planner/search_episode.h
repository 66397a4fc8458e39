#pragma once
// One search, a look at a time. The episode holds what seed 001's rules make
// of each look, so that a search policy only chooses which open region to look
// at next, or stops: best-first the likeliest (Algorithm 2's queue), lawnmower
// and random the next of a fixed order, a user's policy (Python, a test) its
// own. The rules, for the region looked at with prior q (paper: the region's
// queue priority; fixed: `prior`) and posterior p (Eq. 5):
//   FOUND   p >= max_prob (below MAXDEPTH, or at it with found_at_max_depth)
//           -> approach the estimate and judge the approach's evidence again
//              (the second look): still >= max_prob ends the search FOUND;
//              below min_prob (or lost) rejects the region; otherwise it is
//              judged as a LIKELY look
//   at MAXDEPTH: UNKNOWN, the best such p with a location kept (bestFound)
//   REJECT  p < min_prob: dropped (reject: region) or the search ends absent
//           (reject: search)
//   LIKELY  otherwise: split into 4 with margins, each child opened with the
//           posterior of its part of the image (paper) or `prior` (fixed).
// With the finest layout (lawnmower, random) every open region is at MAXDEPTH,
// scored with `prior`, FOUND anywhere, and recorded REJECT below min_prob.
// The search ends when no region is open (the best found if its p reaches
// best_found_min_prob, else absent), on a budget (checked before every look,
// retries and approach views included), or when the policy declares.

#include <chrono>
#include <cstddef>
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

// What a policy does next: look at open()[region], or end the search declaring the best located
// hypothesis so far (present) or nothing (absent).
struct SearchAction {
  enum class Kind { kLook, kDeclarePresent, kDeclareAbsent };
  Kind kind = Kind::kLook;
  std::size_t region = 0;
  static SearchAction Look(std::size_t i) { return {Kind::kLook, i}; }
  static SearchAction DeclarePresent() { return {Kind::kDeclarePresent, 0}; }
  static SearchAction DeclareAbsent() { return {Kind::kDeclareAbsent, 0}; }
};

class SearchEpisode {
 public:
  enum class Layout {
    kQuadtree,  // Algorithms 1-2: the initial rows x cols split, LIKELY regions split
    kFinest,    // the finest regions given, in that order (lawnmower, random)
  };
  // Validates `options`; with kFinest, `finest` holds the regions (FinestRegions, in a policy's order).
  // `analyzer` and `options` must outlive the episode.
  SearchEpisode(RegionAnalyzer& analyzer, const SearchOptions& options, Layout layout = Layout::kQuadtree,
                std::vector<Region> finest = {});

  // The regions still to look at, in the order they were opened; each one's `probability` is its
  // queue priority (the prior share of an initial region, the posterior of a child's part of its
  // parent's image) and its id is unique among them.
  const std::vector<Region>& open() const { return open_; }
  bool done() const { return done_; }
  // Looks at open()[i] (throws when done or i is out of range) and judges the look; the episode may
  // end with it (FOUND, absent, no region left, a budget).
  void Look(std::size_t i);
  // Ends the search: present declares the likeliest located look so far, at any depth (BEST_FOUND;
  // absent when no look located anything), absent declares nothing.
  void Declare(bool present);
  void Act(const SearchAction& action);

  // The latest look (whether it was captured, its evidence and location), null before the first.
  const RegionAnalysis* last_look() const { return last_look_ ? &*last_look_ : nullptr; }
  // The prior the latest look's posterior was taken against.
  double last_prior() const { return last_prior_; }
  // So far; final once done().
  const SearchResult& result() const { return result_; }
  const SearchOptions& options() const { return o_; }
  const RegionAnalyzer& analyzer() const { return analyzer_; }

 private:
  bool OverBudget();
  RegionAnalysis Take(Region& region, const detector::fusion::Settle& settle);
  void Record(const Region& r, RegionOutcome outcome, double p, std::string message = "");
  struct Confirmation {
    RegionOutcome outcome = RegionOutcome::kUnknown;
    double p = 0;
    std::optional<detector::fusion::BoxEstimate> estimate;
    std::string message;
  };
  Confirmation Confirm(const Region& region, double p, const detector::fusion::BoxEstimate& location);
  void Finish(SearchStatus status, double p, std::optional<detector::fusion::BoxEstimate> location);
  // After a look: the end when no region is open, or a budget is spent.
  void AfterLook();

  RegionAnalyzer& analyzer_;
  const SearchOptions& o_;
  Layout layout_;
  std::vector<Region> open_;
  SearchResult result_;
  bool done_ = false;
  int next_id_ = 0;
  double best_p_ = -1;
  std::optional<detector::fusion::BoxEstimate> best_location_;  // bestFound: the likeliest at MAXDEPTH
  double best_any_p_ = -1;                                       // the likeliest located look at any depth
  std::optional<detector::fusion::BoxEstimate> best_any_location_;
  std::optional<RegionAnalysis> last_look_;
  double last_prior_ = 0;
  std::chrono::steady_clock::time_point start_;  // for max_wall_s
};

}  // namespace seeksim::planner
