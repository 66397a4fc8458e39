#pragma once
// `seeksim run` on a green_box scenario: the trials of a GreenBoxExperiment
// (green_box_experiment.h) in full, their scorecard, per-trial JSON and the
// summary table.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "planner/region_search.h"
#include "scenarios/experiments/green_box_scenario.h"
#include "scenarios/experiments/scorecard.h"
#include "scenarios/setup/green_box_layout.h"

namespace seeksim::scenarios {

struct GreenBoxTrial {
  int index = 0;
  std::uint64_t seed = 0;           // DerivedSeed(run seed, index)
  bool present = false;
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();  // x, y, yaw
  planner::SearchResult result;
  double luminosity = 1;
  GreenBoxLayout layout;
  double error_mm = 0;              // present and declared found only: the centre's 3D error
  double yaw_error_deg = 0;         // and its yaw error (modulo a half turn)
  bool success = false;
  std::string error;                // the trial failed with this error (simulation, IK, ...); not success
  double wall_s = 0;
  double detection_s = 0;           // of wall_s, the detector's (ArmRegionAnalyzer::detection_seconds)
  int settled_early = 0;            // looks settled before every sensor read
};

struct GreenBoxSummary {
  Scorecard score;                  // false_positives: false FOUND; missed: false absent
  double travel_m_per_trial = 0;
  double yaw_error_deg_median = 0, yaw_error_deg_p95 = 0;   // over the present trials declared found
  std::vector<GreenBoxTrial> runs;
};

// The search ended without an error, declaring the box present at a location.
bool DeclaredFound(const GreenBoxTrial& trial);
// Scoring only: the 3D and yaw errors against the box's true centre `box_B` and yaw, and the verdict
// (success: within success_error_mm in 3D).
void ScoreGreenBoxTrial(GreenBoxTrial& trial, const Eigen::Vector3d& box_B, double box_yaw, double success_error_mm);
// The trial in the terms every experiment shares.
TrialOutcome GreenBoxOutcome(const GreenBoxTrial& trial);

// Every trial of the scenario in order, a progress line each; per-trial JSON into options.out_dir.
GreenBoxSummary RunGreenBoxTrials(const GreenBoxTrialOptions& options, std::ostream& progress);
std::string FormatSummary(const GreenBoxSummary& summary, const GreenBoxTrialOptions& options);
nlohmann::json SummaryJson(const GreenBoxSummary& summary, const GreenBoxTrialOptions& options);

}  // namespace seeksim::scenarios
