#include "scenarios/bench/search_benchmark.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "planner/region_search.h"
#include "sim/check.h"

namespace seeksim::scenarios {
namespace {

double MeanPresentSnapshots(const GreenBoxSummary& s) {
  double sum = 0;
  int n = 0;
  for (const GreenBoxTrial& t : s.runs) {
    if (!t.present) continue;
    sum += t.result.snapshots;
    ++n;
  }
  return n ? sum / n : 0;
}

}  // namespace

const GreenBoxSummary& SearchBenchmarkResult::of(const std::string& policy) const {
  for (const auto& [name, summary] : policies) {
    if (name == policy) return summary;
  }
  SEEKSIM_THROW("bench search: no run of policy '" << policy << "'");
}

SearchBenchmarkResult RunSearchBenchmark(GreenBoxTrialOptions o, std::ostream& progress) {
  SearchBenchmarkResult r;
  o.out_dir.clear();
  for (const std::string& policy : planner::SearchPolicyNames()) {
    o.policy = policy;
    r.policies.emplace_back(policy, RunGreenBoxTrials(o, progress));
  }
  const double baseline = MeanPresentSnapshots(r.of("lawnmower"));
  r.snapshot_ratio = baseline > 0 ? MeanPresentSnapshots(r.of("best-first")) / baseline : 0;
  return r;
}

std::string FormatSearchBenchmark(const SearchBenchmarkResult& r) {
  std::ostringstream os;
  char line[256];
  std::snprintf(line, sizeof line, "%-34s", "figure");
  os << line;
  for (const auto& [name, summary] : r.policies) {
    std::snprintf(line, sizeof line, " %12s", name.c_str());
    os << line;
  }
  os << "       goal\n";
  auto row = [&](const char* name, double (*figure)(const GreenBoxSummary&), const char* goal) {
    std::snprintf(line, sizeof line, "%-34s", name);
    os << line;
    for (const auto& [policy, summary] : r.policies) {
      std::snprintf(line, sizeof line, " %12.3f", figure(summary));
      os << line;
    }
    std::snprintf(line, sizeof line, " %10s\n", goal);
    os << line;
  };
  row("success rate", [](const GreenBoxSummary& s) { return s.score.success_rate; }, ">= 0.98");
  row("snapshots present, median", [](const GreenBoxSummary& s) { return s.score.snapshots_present_median; }, "<= 10");
  row("snapshots present, worst", [](const GreenBoxSummary& s) { return s.score.snapshots_present_max; }, "<= 15");
  row("snapshots absent, worst", [](const GreenBoxSummary& s) { return s.score.snapshots_absent_max; }, "<= 6");
  row("false FOUND, fraction of trials",
      [](const GreenBoxSummary& s) { return s.score.false_positives / std::max(1.0, 1.0 * s.score.trials); }, "");
  row("3D error mm, median", [](const GreenBoxSummary& s) { return s.score.error_mm_median; }, "<= 5");
  row("3D error mm, p95", [](const GreenBoxSummary& s) { return s.score.error_mm_p95; }, "<= 10");
  row("yaw error deg, median", [](const GreenBoxSummary& s) { return s.yaw_error_deg_median; }, "");
  row("wall s per trial", [](const GreenBoxSummary& s) { return s.score.wall_s_per_trial; }, "");
  std::snprintf(line, sizeof line, "snapshots when present, best-first / lawnmower: %.3f (goal <= 0.5; goals are best-first's)\n",
                r.snapshot_ratio);
  os << line;
  return os.str();
}

nlohmann::json SearchBenchmarkJson(const SearchBenchmarkResult& r, const GreenBoxTrialOptions& o) {
  const GreenBoxSummary& b = r.of("best-first");
  nlohmann::json j = {{"scenario", o.scenario},
                      {"trials", b.score.trials},
                      {"success_rate", b.score.success_rate},
                      {"false_found_rate", b.score.false_positives / std::max(1.0, 1.0 * b.score.trials)},
                      {"snapshots_present_median", b.score.snapshots_present_median},
                      {"snapshots_present_max", b.score.snapshots_present_max},
                      {"snapshots_absent_max", b.score.snapshots_absent_max},
                      {"error3d_mm_median", b.score.error_mm_median},
                      {"error3d_mm_p95", b.score.error_mm_p95},
                      {"yaw_error_deg_median", b.yaw_error_deg_median},
                      {"lawnmower_snapshots_present_median", r.of("lawnmower").score.snapshots_present_median},
                      {"ratio", r.snapshot_ratio},
                      {"seed", o.seed}};
  // Each policy's summary under its name (best_first, lawnmower, random).
  for (const auto& [name, summary] : r.policies) {
    GreenBoxTrialOptions run = o;
    run.policy = name;
    std::string key = name;
    std::replace(key.begin(), key.end(), '-', '_');
    j[key] = SummaryJson(summary, run);
  }
  return j;
}

}  // namespace seeksim::scenarios
