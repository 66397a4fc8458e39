#pragma once
// `seeksim bench search`: the green-box search goals, measured against the
// lawnmower baseline on the same seeded trials in the same run.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "scenarios/trials/green_box_trials.h"

namespace seeksim::scenarios {

struct SearchBenchmarkResult {
  GreenBoxSummary best_first, lawnmower;
  double snapshot_ratio = 0;  // mean snapshots, best-first / lawnmower, present trials
};

// Runs `options` with best-first and again with the lawnmower.
SearchBenchmarkResult RunSearchBenchmark(GreenBoxTrialOptions options, std::ostream& progress);
std::string FormatSearchBenchmark(const SearchBenchmarkResult& r);
nlohmann::json SearchBenchmarkJson(const SearchBenchmarkResult& r, const GreenBoxTrialOptions& options);

}  // namespace seeksim::scenarios
