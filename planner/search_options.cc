#include "planner/search_options.h"

#include <cmath>

#include "sim/check.h"

namespace seeksim::planner {

using options::Bounds;

const options::Schema<SearchOptions>& SearchOptionsSchema() {
  using O = SearchOptions;
  using options::Info;
  static const options::Schema<O> schema({
      options::GridField<O>(Info("initial_split", "--initial-split",
                                 "rows (along y) x cols (along x) of the first regions; 2 x 3: the paper's 6 first images")
                                .Tunable({"initial_rows", "initial_cols"})
                                .In({1, 8}),
                            &O::initial_rows, &O::initial_cols),
      options::IntegerField<O>(Info("max_depth", "--max-depth", "MAXDEPTH: the deepest level of the quadtree, the closest the camera comes")
                                   .Tunable({"MAXDEPTH", "max_depth"})
                                   .In({1, 6}),
                               &O::max_depth),
      options::NumberField<O>(Info("max_prob", "--max-prob", "MaxProbValue: a region's posterior at or above it is FOUND")
                                  .Tunable({"MaxProbValue", "max_prob"})
                                  .In({0, 1}),
                              &O::max_prob),
      options::NumberField<O>(Info("min_prob", "--min-prob", "MinProbValue: below it a region is REJECTed (below max_prob)")
                                  .Tunable({"MinProbValue", "min_prob"})
                                  .In({0, 1}),
                              &O::min_prob),
      options::NumberField<O>(Info("prior", "--prior", "prior probability that the object is in the workspace").In({0, 1, true, false}),
                              &O::prior),
      options::NumberField<O>(Info("margin", "--margin", "overlap of split regions, a fraction of their half side")
                                  .Tunable({"margin"})
                                  .In({0, 1, false, true}),
                              &O::margin),
      options::ChoiceField<O>(Info("region_prior", "--region-prior",
                                   "paper: prior / #splits, then the parent's posterior; fixed: `prior` everywhere")
                                  .OneOf({"paper", "fixed"}),
                              &O::region_prior),
      options::ChoiceField<O>(Info("reject", "--reject", "a REJECT drops the region, or ends the search \"absent\" (Algorithm 1 read literally)")
                                  .OneOf({"region", "search"}),
                              &O::reject),
      options::BooleanField<O>(Info("found_at_max_depth", "--found-at-max-depth", "a region at MAXDEPTH at or above MaxProbValue ends the search FOUND"),
                               &O::found_at_max_depth),
      options::NumberField<O>(Info("best_found_min_prob", "--best-found-min-prob",
                                   "queue empty: the best region at MAXDEPTH declares the object at or above this (Algorithm 1: 0)")
                                  .In({0, 1}),
                              &O::best_found_min_prob),
      options::BooleanField<O>(Info("confirm_on_approach", "--confirm-on-approach",
                                    "a FOUND stands only if the approach's views keep it at or above MaxProbValue | false: the approach "
                                    "only refines the position (section 7 read literally)"),
                               &O::confirm_on_approach),
      options::IntegerField<O>(Info("max_snapshots", "--max-snapshots", "budget: every look counts, retries and approach views too")
                                   .Tunable({"max_snapshots"})
                                   .In({1, 100000}),
                               &O::max_snapshots),
      options::NumberField<O>(Info("max_time_s", "--max-time-s", "budget, simulated seconds (motion and capture, approach included)")
                                  .In({0, 1e6, true, false}),
                              &O::max_time_s),
      options::NumberField<O>(Info("max_wall_s", "--max-wall-s", "budget, wall-clock seconds of one search (0: none; it makes results machine-dependent)")
                                  .In({0, 1e6}),
                              &O::max_wall_s),
      options::IntegerField<O>(Info("view_retries", "--view-retries", "another look at a region whose frame was lost (an injected fault)").In({0, 10}),
                               &O::view_retries),
  });
  return schema;
}

void SearchOptions::Validate() const {
  SearchOptionsSchema().Validate(*this, "search");
  SEEKSIM_THROW_UNLESS(min_prob < max_prob,
                       "search: MinProbValue = " << min_prob << " must be below MaxProbValue = " << max_prob);
  SEEKSIM_THROW_UNLESS(std::isfinite(workspace.side) && workspace.side > 0, "workspace side = " << workspace.side << " must be > 0");
}

const char* RegionPriorName(SearchOptions::RegionPrior rule) {
  return SearchOptionsSchema().Find("region_prior")->info.choices.at(static_cast<size_t>(rule)).c_str();
}

const char* RejectName(SearchOptions::Reject scope) {
  return SearchOptionsSchema().Find("reject")->info.choices.at(static_cast<size_t>(scope)).c_str();
}

}  // namespace seeksim::planner
