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

#include "planner/arm_region_analyzer.h"
#include "planner/region_search.h"

namespace seeksim::scenarios {

struct GreenBoxTrialOptions {
  std::string scenario = "st12_green_box";  // the name it came from (written into the outputs)
  int trials = 10;
  std::uint64_t seed = 1;
  double absent_rate = 0.0;
  std::string policy = "best-first";
  std::string model_dir = "out/green_box_model";
  std::string out_dir;              // per-trial JSON; empty = none
  double success_error_mm = 10.0;
  // Box placements (x, y, yaw): empty = uniformly random; otherwise trial i uses
  // positions[i % P] under luminosities[(i / P) % L] (seed 001's 6 positions x 3 luminosities).
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> luminosities;
  // Without fixed luminosities: each trial's luminosity is drawn uniformly from this range.
  double luminosity_min = 1.0, luminosity_max = 1.0;
  bool clutter = true;              // the scene's non-green clutter stays in the workspace
  bool distractor = false;          // a second, plain green object at a random clear spot
  bool occluder = false;            // a low bench over part of the box (or at a random spot without it)
  double colour_jitter = 0;         // each colour channel of the box scaled by U(1 - j, 1) per trial
  planner::SearchOptions search;
  planner::ViewOptions view;        // view.faults: the injected faults
};

// What a trial laid out in the scene (also written into its JSON, so a report can draw it again).
struct GreenBoxLayout {
  bool present = false, clutter = true;
  Eigen::Vector3d box = Eigen::Vector3d::Zero();                // x, y, yaw
  std::optional<Eigen::Vector2d> distractor;
  std::optional<Eigen::Vector3d> occluder;                      // x, y, yaw
  Eigen::Vector3d colour = Eigen::Vector3d::Ones();             // the box's colour scale
  double luminosity = 1;                                        // the index's light scale (before the view's and the faults')
};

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

struct GreenBoxScene;
// Lays out trial (or dataset frame) `index` in the scene: clutter, box (random, fixed or absent),
// distractor, occluder and box colour, drawing from `rng`.
GreenBoxLayout SetUpGreenBoxTrial(GreenBoxScene& scene, const GreenBoxTrialOptions& options, int index, bool present,
                                  std::mt19937_64& rng);
// Puts a recorded layout back into the scene.
void ApplyGreenBoxLayout(GreenBoxScene& scene, const GreenBoxLayout& layout);

GreenBoxSummary RunGreenBoxTrials(const GreenBoxTrialOptions& options, std::ostream& progress);
std::string FormatSummary(const GreenBoxSummary& summary, const GreenBoxTrialOptions& options);
nlohmann::json SummaryJson(const GreenBoxSummary& summary, const GreenBoxTrialOptions& options);
nlohmann::json TrialJson(const GreenBoxTrial& trial);
// Back from TrialJson (what a report needs: presence, truth, luminosity, status, snapshots, success,
// error, the regions looked at and the estimate's centre). Throws naming `source` on a missing field.
GreenBoxTrial TrialFromJson(const nlohmann::json& json, const std::string& source);

}  // namespace seeksim::scenarios
