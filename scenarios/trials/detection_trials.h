#pragma once
// `seeksim run` on a detection scenario: the trials of a DetectionExperiment
// (detection_experiment.h) in full, their scorecard and the summary table.

#include <nlohmann/json.hpp>
#include <ostream>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/experiments/detection_scenario.h"
#include "scenarios/experiments/scorecard.h"

namespace seeksim::scenarios {

struct DetectionTrial {
  int index = 0;
  std::uint64_t seed = 0;               // DerivedSeed(run seed, index)
  bool present = false;
  int views = 0;                        // views taken (snapshots), including lost ones
  int lost_views = 0;
  int looks = 0;                        // views scored (not lost)
  int views_to_detect = 0;              // views taken when the first detection came; 0 = none
  int detections = 0;                   // of the last scored view
  int false_positives = 0, missed = 0;  // of the view that was scored
  bool success = false;
  // A true detection's position error (drawer top centre, fingertip); none for a target described by
  // its surfaces alone (a box, the microwave).
  std::optional<double> error_mm;
  std::string error;                    // the trial ended by an error: no view was reachable, or the simulation failed
  std::vector<std::string> messages;    // why each lost view was lost
  double wall_s = 0;
};

struct DetectionSummary {
  Scorecard score;                      // snapshots_*: views
  std::vector<DetectionTrial> runs;
};

// The trial in the terms every experiment shares.
TrialOutcome DetectionOutcome(const DetectionTrial& trial);

DetectionSummary RunDetectionTrials(const DetectionScenario& scenario, std::ostream& progress);
std::string FormatDetectionSummary(const DetectionSummary& summary, const DetectionScenario& scenario);
// One trial's entry of the summary's "runs".
nlohmann::json DetectionTrialJson(const DetectionTrial& trial);
nlohmann::json DetectionSummaryJson(const DetectionSummary& summary, const DetectionScenario& scenario);

}  // namespace seeksim::scenarios
