#pragma once
// `seeksim robustness`: one scenario's closed-loop trials repeated at each
// level of one or more injected faults (sim/fault_injection.h), on the same
// seeded trials, for the green-box search (kind: green_box) and target
// detection (kind: detection, e.g. the drawer). Per level: success rate,
// snapshots (views) per trial, localization error, trials ended by an error and
// views lost. Levels are given from mild to severe; the report names, per
// fault, the last level before the success rate first falls below 90%.

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "scenarios/experiments/experiment.h"
#include "scenarios/experiments/sweep_levels.h"

namespace seeksim::scenarios {

struct RobustnessLevel {
  double level = 0;
  Scorecard score;
};

struct RobustnessCurve {
  std::string fault;
  std::vector<RobustnessLevel> levels;
  std::optional<double> last_level_at_90;  // none: below 90% already at the first level
  // The same against 90% of the first (mildest) level's success rate, for experiments whose
  // fault-free success is itself below 90% (single-view drawer detection).
  std::optional<double> last_level_at_90_of_first;
};

struct RobustnessReport {
  std::string scenario, kind;
  std::uint64_t seed = 0;
  int trials = 0;
  std::vector<RobustnessCurve> curves;
};

// `experiment` run at each level of each fault, one fault at a time (the others as its scenario sets
// them), on the same seeded trials. Throws when the experiment's kind injects no faults.
RobustnessReport RunRobustness(Experiment& experiment, const std::vector<SweptParameter>& faults, std::ostream& progress);
std::string FormatRobustness(const RobustnessReport& report);
nlohmann::json RobustnessJson(const RobustnessReport& report);

}  // namespace seeksim::scenarios
