#pragma once
// `seeksim bench search`: the green-box search goals, measured against the
// lawnmower baseline on the same seeded trials in the same run, beside every
// other registered search policy.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "scenarios/trials/green_box_trials.h"

namespace seeksim::scenarios {

struct SearchBenchmarkResult {
  // Every registered search policy (planner::SearchPolicyNames(): best-first first) on the same trials.
  std::vector<std::pair<std::string, GreenBoxSummary>> policies;
  const GreenBoxSummary& of(const std::string& policy) const;
  double snapshot_ratio = 0;  // mean snapshots, best-first / lawnmower, present trials
};

// Runs `options` with every registered search policy, each on the same seeded trials.
SearchBenchmarkResult RunSearchBenchmark(GreenBoxTrialOptions options, std::ostream& progress);
std::string FormatSearchBenchmark(const SearchBenchmarkResult& r);
nlohmann::json SearchBenchmarkJson(const SearchBenchmarkResult& r, const GreenBoxTrialOptions& options);

}  // namespace seeksim::scenarios
