#include "planner/search_episode.h"

#include <algorithm>

#include "planner/region_search.h"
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

SearchEpisode::SearchEpisode(RegionAnalyzer& analyzer, const SearchOptions& options, Layout layout, std::vector<Region> finest)
    : analyzer_(analyzer), o_(options), layout_(layout), start_(std::chrono::steady_clock::now()) {
  o_.Validate();
  if (layout_ == Layout::kQuadtree) {
    SEEKSIM_THROW_UNLESS(finest.empty(), "SearchEpisode: regions are given only with the finest layout");
    open_ = InitialSplit(o_.workspace, o_.initial_rows, o_.initial_cols, o_.prior);
  } else {
    SEEKSIM_THROW_UNLESS(!finest.empty(), "SearchEpisode: the finest layout needs its regions");
    open_ = std::move(finest);
  }
  // Provisional ids keep the initial order among equal priors (a look gives the region its own id).
  int order = 0;
  for (Region& r : open_) r.id = -1000 + (++order);
}

bool SearchEpisode::OverBudget() {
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

RegionAnalysis SearchEpisode::Take(Region& region, const detector::fusion::Settle& settle) {
  region.id = next_id_++;
  RegionAnalysis a;
  for (int attempt = 0; attempt <= o_.view_retries; ++attempt) {
    if (attempt > 0 && OverBudget()) break;  // no budget for another look: the search ends after this one
    a = analyzer_.Analyze(region, settle);
    result_.time_s += a.time_s;
    result_.travel_m += a.travel_m;
    // A lost frame was taken all the same.
    if (a.captured || a.lost) ++result_.snapshots;
    result_.lost_views += a.lost;
    if (!a.lost) break;
    if (attempt > 0) a.message += " (look " + std::to_string(attempt + 1) + ")";
  }
  last_look_ = a;
  return a;
}

void SearchEpisode::Record(const Region& r, RegionOutcome outcome, double p, std::string message) {
  result_.steps.push_back({r, outcome, p, std::move(message), last_look_ ? last_look_->scores : std::nullopt});
}

SearchEpisode::Confirmation SearchEpisode::Confirm(const Region& region, double p, const detector::fusion::BoxEstimate& location) {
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
  if (!o_.confirm_on_approach) {  // the paper's: the approach refines where the box is, never whether
    Record(region, RegionOutcome::kFound, p);
    return {RegionOutcome::kFound, p, r.estimate.value_or(location), ""};
  }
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

void SearchEpisode::Finish(SearchStatus status, double p, std::optional<detector::fusion::BoxEstimate> location) {
  result_.status = status;
  result_.probability = p;
  result_.location = std::move(location);
  if (result_.message.empty()) result_.message = SearchStatusName(status);
  open_.clear();
  done_ = true;
}

void SearchEpisode::AfterLook() {
  if (done_) return;
  if (open_.empty()) {
    if (best_location_ && best_p_ >= o_.best_found_min_prob) return Finish(SearchStatus::kBestFound, best_p_, best_location_);
    return Finish(SearchStatus::kAbsent, std::max(best_p_, 0.0), std::nullopt);
  }
  if (OverBudget()) Finish(SearchStatus::kBudgetExhausted, std::max(best_p_, 0.0), best_location_);
}

void SearchEpisode::Look(std::size_t i) {
  SEEKSIM_THROW_UNLESS(!done_, "SearchEpisode::Look: the search has ended (" << result_.message << ")");
  SEEKSIM_THROW_UNLESS(i < open_.size(), "SearchEpisode::Look: region " << i << " is not open (" << open_.size()
                                                                         << " regions are)");
  if (OverBudget()) return Finish(SearchStatus::kBudgetExhausted, std::max(best_p_, 0.0), best_location_);
  Region region = open_[i];
  open_.erase(open_.begin() + static_cast<std::ptrdiff_t>(i));
  const bool finest = layout_ == Layout::kFinest;
  const bool deepest = finest || region.depth >= o_.max_depth;
  const bool paper = !finest && o_.region_prior == SearchOptions::RegionPrior::kPaper;
  const double prior = paper ? region.probability : o_.prior;
  // What this look settles: below MAXDEPTH a rejection under min_prob; at MAXDEPTH no best found under
  // best_found_min_prob (nor a FOUND, where one may be declared there); in the finest layout a
  // rejection or no best found. Never a FOUND: the approach starts from the look's posterior, so its
  // value, not only its side of max_prob, decides what follows.
  const double deepest_below = std::min(o_.best_found_min_prob, o_.found_at_max_depth ? o_.max_prob : 1.0);
  const double below = finest ? std::min(o_.min_prob, o_.best_found_min_prob) : deepest ? deepest_below : o_.min_prob;
  last_prior_ = prior;
  const RegionAnalysis a = Take(region, {prior, below, 2.0});
  if (!a.captured) {
    Record(region, RegionOutcome::kUnreachable, 0, a.message);
    return AfterLook();
  }
  double p = a.evidence.Posterior(prior);
  std::optional<detector::fusion::BoxEstimate> location = a.location;
  std::string message;
  if ((!deepest || finest || o_.found_at_max_depth) && p >= o_.max_prob && a.location) {
    const Confirmation c = Confirm(region, p, *a.location);
    if (c.outcome == RegionOutcome::kFound) return Finish(SearchStatus::kFound, c.p, c.estimate);
    if (c.outcome != RegionOutcome::kLikely) return AfterLook();
    p = c.p, location = c.estimate, message = c.message;  // likely still: judged as a LIKELY look
  }
  if (location && p > best_any_p_) best_any_p_ = p, best_any_location_ = location;
  if (deepest) {
    Record(region, finest && p < o_.min_prob ? RegionOutcome::kRejected : RegionOutcome::kUnknown, p, message);
    if (p > best_p_ && location) best_p_ = p, best_location_ = location;
    return AfterLook();
  }
  if (p < o_.min_prob) {
    Record(region, RegionOutcome::kRejected, p);
    if (o_.reject == SearchOptions::Reject::kSearch) return Finish(SearchStatus::kAbsent, p, std::nullopt);
    return AfterLook();
  }
  Record(region, RegionOutcome::kLikely, p, message);
  std::vector<Region> children = Split(region, o_.margin);
  const std::vector<detector::fusion::Evidence> child_evidence = analyzer_.ChildEvidence(children);
  SEEKSIM_THROW_UNLESS(child_evidence.size() == children.size(), "analyzer '" << analyzer_.name() << "' gave "
                                                                              << child_evidence.size() << " child evidences for "
                                                                              << children.size() << " children");
  for (std::size_t c = 0; c < children.size(); ++c) {
    children[c].probability = child_evidence[c].Posterior(paper ? p : o_.prior);
    children[c].parent = region.id;
    children[c].id = 1000000 + next_id_ * 4 + static_cast<int>(c);
    open_.push_back(children[c]);
  }
  AfterLook();
}

void SearchEpisode::Declare(bool present) {
  SEEKSIM_THROW_UNLESS(!done_, "SearchEpisode::Declare: the search has ended (" << result_.message << ")");
  if (present && best_any_location_) {
    result_.message = "declared present by the policy";
    return Finish(SearchStatus::kBestFound, best_any_p_, best_any_location_);
  }
  result_.message = present ? "declared present by the policy with no located look: absent" : "declared absent by the policy";
  Finish(SearchStatus::kAbsent, std::max(best_p_, 0.0), std::nullopt);
}

void SearchEpisode::Act(const SearchAction& action) {
  switch (action.kind) {
    case SearchAction::Kind::kLook: return Look(action.region);
    case SearchAction::Kind::kDeclarePresent: return Declare(true);
    case SearchAction::Kind::kDeclareAbsent: return Declare(false);
  }
}

}  // namespace seeksim::planner
