#pragma once
// `seeksim compare`: methods side by side on the same trials (issue 38). A
// profile is a method: whose sensors judge the looks and how the search
// decides. Every profile runs every scenario's trials from the scenario's
// seed, so trial i lays out the same box (or none), clutter and luminosity
// for each: the comparison is paired, and says so only after checking it.
//
// A profile is a green_box scenario file whose `detector`, `model` and
// `search` fields, those it writes, override the scenario's; `paper` names the
// shipped st12_paper (seed 001's sensors and Algorithms 1-2 as the paper runs
// them) and `seeksim` the shipped st12_green_box (seeksim's).

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "scenarios/experiments/green_box_scenario.h"
#include "scenarios/experiments/scorecard.h"

namespace seeksim::scenarios {

// `scenario` as `profile` (a name above or a scenario file) runs it. Throws naming the profile's file
// and field on a bad profile.
GreenBoxTrialOptions WithProfile(GreenBoxTrialOptions scenario, const std::string& profile);
// The name a profile is shown by: `paper`, `seeksim`, or its file's stem.
std::string ProfileLabel(const std::string& profile);

struct ComparisonRow {
  std::string scenario, profile;
  std::string detector;                  // the profile's detector profile (seeksim | paper)
  Scorecard score;
  double false_found_rate = 0;           // false FOUNDs per trial
  double false_absent_rate = 0;          // boxes declared absent per trial with the box
  double travel_m_per_trial = 0;
  // Per trial, what it laid out: the box's (x, y, yaw), or none; equal across a scenario's rows.
  std::vector<std::optional<Eigen::Vector3d>> layouts;
};

struct ComparisonReport {
  std::vector<std::string> scenarios, profiles;  // as given
  int trials = 0;                                // per scenario and profile (0: each scenario's own)
  std::vector<ComparisonRow> rows;               // scenario-major, profiles in the order given
};

// Runs every scenario (green_box) under every profile, `trials` each (0: the scenario's). Throws
// before any trial on a bad scenario or profile, and after a scenario's runs if two profiles did not
// lay out the same trials.
ComparisonReport RunComparison(const std::vector<std::string>& scenarios, const std::vector<std::string>& profiles, int trials,
                               std::ostream& progress);
std::string FormatComparison(const ComparisonReport& report);
// Keys: rows[] with scenario, profile, detector, trials, present_trials, success_rate,
// false_found_rate, false_absent_rate, snapshots_present_median, snapshots_present_max,
// snapshots_absent_max, error3d_mm_median, error3d_mm_p95, wall_s_per_trial, travel_m_per_trial;
// and paired (true), seeds{scenario: seed}.
nlohmann::json ComparisonJson(const ComparisonReport& report);

}  // namespace seeksim::scenarios
