#pragma once
// `seeksim run st12_green_box`: seeded closed-loop trials of the green-box
// search. Each trial places the box uniformly at random in position and yaw
// (or, at --absent-rate, leaves it out), runs the search with the ST12 and
// the fusion detector, and scores against ground truth.
// Success: a present box declared found within `success_error_mm` of its
// true centre, or an absent box not declared found.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "planner/region_search.h"
#include "scenarios/experiments/green_box_scenario.h"
#include "scenarios/setup/green_box_layout.h"

namespace seeksim::scenarios {



struct GreenBoxTrial {
  int index = 0;
  bool present = false;
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();  // x, y, yaw
  planner::SearchResult result;
  double luminosity = 1;
  GreenBoxLayout layout;
  double error_mm = 0;              // present and declared found only
  bool success = false;
  std::string error;                // the trial failed with this error (simulation, IK, ...); not success
  double wall_s = 0;
};

struct GreenBoxSummary {
  int trials = 0, present = 0;
  double success_rate = 0;
  int false_found = 0, false_absent = 0, trial_errors = 0;
  int lost_views = 0;               // views whose frame was lost or whose detection failed
  double snapshots_present_median = 0, snapshots_present_max = 0, snapshots_absent_max = 0;
  double error_mm_median = 0, error_mm_p95 = 0;
  double wall_s_per_trial = 0, travel_m_per_trial = 0;
  std::vector<GreenBoxTrial> runs;
};


GreenBoxSummary RunGreenBoxTrials(const GreenBoxTrialOptions& options, std::ostream& progress);
std::string FormatSummary(const GreenBoxSummary& summary, const GreenBoxTrialOptions& options);
nlohmann::json SummaryJson(const GreenBoxSummary& summary, const GreenBoxTrialOptions& options);
nlohmann::json TrialJson(const GreenBoxTrial& trial);
// Back from TrialJson (what a report needs: presence, truth, luminosity, status, snapshots, success,
// error, the regions looked at and the estimate's centre). Throws naming `source` on a missing field.
GreenBoxTrial TrialFromJson(const nlohmann::json& json, const std::string& source);

}  // namespace seeksim::scenarios
