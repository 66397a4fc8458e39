#include "scenarios/bench/search_benchmark.h"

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
  row("localization error mm, median", b.score.error_mm_median, r.lawnmower.score.error_mm_median, "<= 5");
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
  return {{"best_first", SummaryJson(r.best_first, best)},
          {"lawnmower", SummaryJson(r.lawnmower, lawn)},
          {"ratio", r.snapshot_ratio},
          {"seed", o.seed}};
}

}  // namespace seeksim::scenarios
