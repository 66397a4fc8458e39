#pragma once
// Closed-loop trials of a detection scenario: each trial places the target (or
// not), looks at it from a random view near the arm's home view, applies the
// sensor model and the injected faults, and runs the real graph detector. A lost
// frame or a failed detection (an exception, injected or not) is recorded and
// retried from a new view; a trial ends with the first detection that ran.
// Success: the target found within 5 cm (scoring against ground truth), or no
// detection when it is absent.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "scenarios/experiments/detection_scenario.h"

namespace seeksim::scenarios {

struct DetectionTrial {
  int index = 0;
  bool present = false;
  int views = 0;                        // views taken (snapshots), including lost ones
  int lost_views = 0;
  int detections = 0;
  bool success = false;
  double error_mm = 0;                  // a true detection's position error
  std::string error;                    // the trial ended by an error: no view succeeded, or the simulation failed
  std::vector<std::string> messages;    // why each lost view was lost
};

struct DetectionSummary {
  int trials = 0, present = 0;
  double success_rate = 0;
  int trial_errors = 0, lost_views = 0, false_positives = 0, missed = 0;
  double views_mean = 0, views_max = 0;
  double error_mm_median = 0, error_mm_p95 = 0;
  double wall_s_per_trial = 0;
  std::vector<DetectionTrial> runs;
};

DetectionSummary RunDetectionTrials(const DetectionScenario& scenario, std::ostream& progress);
std::string FormatDetectionSummary(const DetectionSummary& summary, const DetectionScenario& scenario);
nlohmann::json DetectionSummaryJson(const DetectionSummary& summary, const DetectionScenario& scenario);

}  // namespace seeksim::scenarios
