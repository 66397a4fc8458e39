#pragma once
// `seeksim calibration`: whether a search's region posteriors mean what they
// say (issue 38). Every look a green_box run takes is one forecast: the
// posterior the search gave the region it looked at, against the ground
// truth of whether the box's centre lies in that region's catchment: the
// region grown by the scenario's catch margin, where the detector lets a box
// belong to it and where training labelled a region sample present (a box
// 2 cm beyond a region's edge is in its view and belongs to it and to its
// neighbour). Pooled over the trials, the looks give a
// reliability table (posterior bins: the mean posterior against the share of
// looks whose region held the box), the expected calibration error (the bins'
// |mean posterior - share|, weighted by their looks) and the Brier score
// (the mean squared difference between posterior and outcome). The same two
// figures against the bare footprint (no catch margin) are reported beside
// them. A look with no reading (unreachable, or its frame lost) forecasts
// nothing and is left out.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "scenarios/experiments/green_box_scenario.h"
#include "scenarios/trials/green_box_trials.h"

namespace seeksim::scenarios {

struct CalibrationBin {
  double low = 0, high = 0;   // posterior in [low, high) (the last bin includes 1)
  int looks = 0;
  double mean_posterior = 0;
  double observed = 0;        // share of its looks whose region held the box
};

struct CalibrationReport {
  std::string scenario, profile;
  std::uint64_t seed = 0;
  int trials = 0, looks = 0, holding = 0;  // looks whose region's catchment held the box
  double catch_margin_m = 0;
  double ece = 0, brier = 0;
  double ece_footprint = 0, brier_footprint = 0;  // against the region's footprint alone
  std::vector<CalibrationBin> bins;
};

// The looks of `runs` (a green_box run's trials) in `bins` equal bins of the posterior (1-100), a look's
// region holding the box where its centre lies within `catch_margin_m` of the region (>= 0).
CalibrationReport Calibrate(const std::vector<GreenBoxTrial>& runs, int bins, double catch_margin_m);
// Runs `options` and calibrates its looks; `profile` names the method in the report.
CalibrationReport RunCalibration(const GreenBoxTrialOptions& options, const std::string& profile, int bins, std::ostream& progress);
std::string FormatCalibration(const CalibrationReport& report);
// Keys: scenario, profile, seed, trials, looks, holding, catch_margin_m, ece, brier, ece_footprint,
// brier_footprint, bins[] (low, high, looks, mean_posterior, observed).
nlohmann::json CalibrationJson(const CalibrationReport& report);

}  // namespace seeksim::scenarios
