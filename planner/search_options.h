#pragma once
// The settings of a region search (planner/region_search.h) and their one
// table (sim/option_schema.h): the scenario files' `search:` section, the CLI's
// flags, the tuning grid's names, the bounds Validate checks and the docs'
// table of docs/scenarios.md all come from SearchOptionsSchema().

#include <cstdint>

#include "planner/region.h"
#include "sim/option_schema.h"

namespace seeksim::planner {

struct SearchOptions {
  Workspace workspace;
  int initial_rows = 2;          // the initial split: rows along base y ...
  int initial_cols = 3;          // ... by columns along base x (2 x 3: the paper's 6 first images)
  int max_depth = 3;             // MAXDEPTH
  double max_prob = 0.9;         // MaxProbValue
  double min_prob = 0.1;         // MinProbValue
  double prior = 0.5;            // prior probability that the object is in the workspace
  double margin = 0.15;          // overlap of split regions, fraction of their half side
  bool found_at_max_depth = true;
  double best_found_min_prob = 0.5;  // a best found at MAXDEPTH declares the object at or above this
  // The approach after a FOUND multiplies its views' evidence into the posterior, which must stay at or
  // above max_prob; false: the approach only refines the position (section 7), the FOUND stands.
  bool confirm_on_approach = true;
  enum class RegionPrior { kPaper, kFixed } region_prior = RegionPrior::kPaper;
  enum class Reject { kRegion, kSearch } reject = Reject::kRegion;
  int max_snapshots = 80;        // budget
  int view_retries = 1;          // another look at a region whose frame was lost or whose detection failed
  double max_time_s = 600;       // budget, simulated seconds
  double max_wall_s = 0;         // budget, wall-clock seconds of the whole search (0: none; results then
                                 // depend on the machine, so it is off unless asked for)
  std::uint64_t seed = 1;        // for the random policy (each trial's own, not a setting)
  // Throws naming the field and value of any setting outside the schema's bounds, or
  // MinProbValue >= MaxProbValue.
  void Validate() const;
};

// Every setting of SearchOptions but the workspace and the seed, in the order the docs list them.
const options::Schema<SearchOptions>& SearchOptionsSchema();

// The YAML and CLI spellings (the schema's choices): paper | fixed, region | search.
const char* RegionPriorName(SearchOptions::RegionPrior rule);
const char* RejectName(SearchOptions::Reject scope);

}  // namespace seeksim::planner
