#include "scenarios/experiments/scorecard.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "scenarios/experiments/statistics.h"
#include "sim/check.h"

namespace seeksim::scenarios {

Scorecard ScoreTrials(const std::string& scenario, const std::string& kind, std::uint64_t seed,
                      const std::vector<TrialOutcome>& outcomes) {
  SEEKSIM_THROW_UNLESS(!outcomes.empty(), scenario << ": no trials to score");
  Scorecard s;
  s.scenario = scenario;
  s.kind = kind;
  s.seed = seed;
  s.trials = static_cast<int>(outcomes.size());
  std::vector<double> present, absent, errors;
  double wall = 0;
  for (const TrialOutcome& t : outcomes) {
    s.present += t.present;
    s.success_rate += t.success;
    s.false_positives += t.false_positives;
    s.missed += t.missed;
    s.trial_errors += !t.error.empty();
    s.lost_views += t.lost_views;
    s.snapshots_mean += static_cast<double>(t.snapshots) / s.trials;
    s.snapshots_max = std::max<double>(s.snapshots_max, t.snapshots);
    (t.present ? present : absent).push_back(t.snapshots);
    if (t.error_mm) errors.push_back(*t.error_mm);
    wall += t.wall_s;
  }
  s.success_rate /= s.trials;
  s.snapshots_present_median = Quantile(present, 0.5);
  s.snapshots_present_max = present.empty() ? 0 : *std::max_element(present.begin(), present.end());
  s.snapshots_absent_max = absent.empty() ? 0 : *std::max_element(absent.begin(), absent.end());
  s.error_mm_median = Quantile(errors, 0.5);
  s.error_mm_p95 = Quantile(errors, 0.95);
  s.wall_s_per_trial = wall / s.trials;
  return s;
}

nlohmann::json ScorecardJson(const Scorecard& s) {
  return {{"scenario", s.scenario},
          {"kind", s.kind},
          {"seed", s.seed},
          {"trials", s.trials},
          {"present_trials", s.present},
          {"success_rate", s.success_rate},
          {"false_positives", s.false_positives},
          {"missed", s.missed},
          {"trial_errors", s.trial_errors},
          {"lost_views", s.lost_views},
          {"snapshots_mean", s.snapshots_mean},
          {"snapshots_max", s.snapshots_max},
          {"snapshots_present_median", s.snapshots_present_median},
          {"snapshots_present_max", s.snapshots_present_max},
          {"snapshots_absent_max", s.snapshots_absent_max},
          {"error_mm_median", s.error_mm_median},
          {"error_mm_p95", s.error_mm_p95},
          {"wall_s_per_trial", s.wall_s_per_trial}};
}

Scorecard ScorecardFromJson(const nlohmann::json& j, const std::string& source) {
  try {
    Scorecard s;
    s.scenario = j.at("scenario");
    s.kind = j.at("kind");
    s.seed = j.at("seed");
    s.trials = j.at("trials");
    s.present = j.at("present_trials");
    s.success_rate = j.at("success_rate");
    s.false_positives = j.at("false_positives");
    s.missed = j.at("missed");
    s.trial_errors = j.at("trial_errors");
    s.lost_views = j.at("lost_views");
    s.snapshots_mean = j.at("snapshots_mean");
    s.snapshots_max = j.at("snapshots_max");
    s.snapshots_present_median = j.at("snapshots_present_median");
    s.snapshots_present_max = j.at("snapshots_present_max");
    s.snapshots_absent_max = j.at("snapshots_absent_max");
    s.error_mm_median = j.at("error_mm_median");
    s.error_mm_p95 = j.at("error_mm_p95");
    s.wall_s_per_trial = j.at("wall_s_per_trial");
    return s;
  } catch (const nlohmann::json::exception& e) {
    SEEKSIM_THROW(source << ": not a scorecard (" << e.what() << ")");
  }
}

std::string FormatScorecard(const Scorecard& s) {
  std::ostringstream os;
  os << s.scenario << " (" << s.kind << "): " << s.trials << " trials (" << s.present << " with the target), seed " << s.seed
     << "\n";
  char line[160];
  const std::pair<const char*, double> rows[] = {
      {"success rate", s.success_rate},          {"false positives", s.false_positives},
      {"missed targets", s.missed},              {"trials ended by an error", s.trial_errors},
      {"views lost (frame, detector)", s.lost_views}, {"snapshots per trial, mean", s.snapshots_mean},
      {"snapshots per trial, worst", s.snapshots_max}, {"position error mm, median", s.error_mm_median},
      {"position error mm, p95", s.error_mm_p95}, {"wall s per trial", s.wall_s_per_trial}};
  for (const auto& [name, value] : rows) {
    std::snprintf(line, sizeof line, "  %-30s %10.3f\n", name, value);
    os << line;
  }
  return os.str();
}

std::string ProgressLine(const TrialOutcome& t, int trials) {
  std::ostringstream os;
  os << "trial " << t.index + 1 << "/" << trials << ": " << t.description << (t.success ? "" : "  FAIL") << " ("
     << t.wall_s << " s)\n";
  return os.str();
}

}  // namespace seeksim::scenarios
