#include "scenarios/bench/search_benchmark.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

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

SearchBenchmarkResult RunSearchBenchmark(GreenBoxTrialOptions o, std::ostream& progress) {
  SearchBenchmarkResult r;
  o.out_dir.clear();
  o.policy = "best-first";
  r.best_first = RunGreenBoxTrials(o, progress);
  o.policy = "lawnmower";
  r.lawnmower = RunGreenBoxTrials(o, progress);
  const double baseline = MeanPresentSnapshots(r.lawnmower);
  r.snapshot_ratio = baseline > 0 ? MeanPresentSnapshots(r.best_first) / baseline : 0;
  return r;
}

std::string FormatSearchBenchmark(const SearchBenchmarkResult& r) {
  std::ostringstream os;
  char line[256];
  const GreenBoxSummary& b = r.best_first;
  std::snprintf(line, sizeof line, "%-34s %12s %12s %10s\n", "figure", "best-first", "lawnmower", "goal");
  os << line;
  auto row = [&](const char* name, double a, double l, const char* goal) {
    std::snprintf(line, sizeof line, "%-34s %12.3f %12.3f %10s\n", name, a, l, goal);
    os << line;
  };
  row("success rate", b.score.success_rate, r.lawnmower.score.success_rate, ">= 0.98");
  row("snapshots present, median", b.score.snapshots_present_median, r.lawnmower.score.snapshots_present_median, "<= 10");
  row("snapshots present, worst", b.score.snapshots_present_max, r.lawnmower.score.snapshots_present_max, "<= 15");
  row("snapshots absent, worst", b.score.snapshots_absent_max, r.lawnmower.score.snapshots_absent_max, "<= 6");
  row("false FOUND, fraction of trials", b.score.false_positives / std::max(1.0, 1.0 * b.score.trials),
      r.lawnmower.score.false_positives / std::max(1.0, 1.0 * r.lawnmower.score.trials), "");
  row("3D error mm, median", b.score.error_mm_median, r.lawnmower.score.error_mm_median, "<= 5");
  row("3D error mm, p95", b.score.error_mm_p95, r.lawnmower.score.error_mm_p95, "<= 10");
  row("yaw error deg, median", b.yaw_error_deg_median, r.lawnmower.yaw_error_deg_median, "");
  row("wall s per trial", b.score.wall_s_per_trial, r.lawnmower.score.wall_s_per_trial, "");
  std::snprintf(line, sizeof line, "snapshots when present, best-first / lawnmower: %.3f (goal <= 0.5)\n", r.snapshot_ratio);
  os << line;
  return os.str();
}

nlohmann::json SearchBenchmarkJson(const SearchBenchmarkResult& r, const GreenBoxTrialOptions& o) {
  GreenBoxTrialOptions lawn = o;
  lawn.policy = "lawnmower";
  GreenBoxTrialOptions best = o;
  best.policy = "best-first";
  const GreenBoxSummary& b = r.best_first;
  return {{"scenario", o.scenario},
          {"trials", b.score.trials},
          {"success_rate", b.score.success_rate},
          {"false_found_rate", b.score.false_positives / std::max(1.0, 1.0 * b.score.trials)},
          {"snapshots_present_median", b.score.snapshots_present_median},
          {"snapshots_present_max", b.score.snapshots_present_max},
          {"snapshots_absent_max", b.score.snapshots_absent_max},
          {"error3d_mm_median", b.score.error_mm_median},
          {"error3d_mm_p95", b.score.error_mm_p95},
          {"yaw_error_deg_median", b.yaw_error_deg_median},
          {"lawnmower_snapshots_present_median", r.lawnmower.score.snapshots_present_median},
          {"best_first", SummaryJson(r.best_first, best)},
          {"lawnmower", SummaryJson(r.lawnmower, lawn)},
          {"ratio", r.snapshot_ratio},
          {"seed", o.seed}};
}

}  // namespace seeksim::scenarios
