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

#include "scenarios/experiments/sweep_levels.h"

namespace seeksim::scenarios {

struct RobustnessOptions {
  std::string scenario;
  std::vector<SweptParameter> faults;  // name = a fault of sim::FaultOptions
  int trials = 0;                      // 0 = the scenario's
  std::string model_dir;               // green box: the trained detector; empty = the scenario's
};

struct RobustnessLevel {
  double level = 0;
  int trials = 0;
  double success_rate = 0;
  double snapshots_mean = 0;
  double error_mm_median = 0;
  int trial_errors = 0;
  int lost_views = 0;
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

RobustnessReport RunRobustness(const RobustnessOptions& options, std::ostream& progress);
std::string FormatRobustness(const RobustnessReport& report);
nlohmann::json RobustnessJson(const RobustnessReport& report);

}  // namespace seeksim::scenarios
