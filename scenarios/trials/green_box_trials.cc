#include "scenarios/trials/green_box_trials.h"

#include <cstdio>
#include <sstream>

#include "scenarios/experiments/build_info.h"
#include "scenarios/trials/green_box_experiment.h"

namespace seeksim::scenarios {

bool DeclaredFound(const GreenBoxTrial& t) {
  return t.error.empty() && t.result.declared_present() && t.result.location.has_value();
}

void ScoreGreenBoxTrial(GreenBoxTrial& t, const Eigen::Vector3d& box_B, double success_error_mm) {
  const bool declared = DeclaredFound(t);
  if (t.error.empty() && t.present && declared) {
    t.error_mm = 1000 * (t.result.location->centre_B.head<2>() - box_B.head<2>()).norm();
    t.success = t.error_mm <= success_error_mm;
  } else {
    t.success = t.error.empty() && !t.present && !declared;
  }
}

TrialOutcome GreenBoxOutcome(const GreenBoxTrial& t) {
  const bool declared = DeclaredFound(t);
  TrialOutcome o;
  o.index = t.index;
  o.seed = t.seed;
  o.present = t.present;
  o.success = t.success;
  o.false_positives = t.error.empty() && !t.present && declared;
  o.missed = t.error.empty() && t.present && !declared;
  o.snapshots = t.result.snapshots;
  o.lost_views = t.result.lost_views;
  if (t.present && declared) o.error_mm = t.error_mm;
  o.error = t.error;
  o.wall_s = t.wall_s;
  std::ostringstream d;
  d << (t.present ? "present" : "absent") << ", ";
  if (!t.error.empty()) {
    d << "ERROR " << t.error;
  } else {
    d << planner::SearchStatusName(t.result.status) << " after " << t.result.snapshots << " snapshots";
    if (t.present && declared) d << ", error " << t.error_mm << " mm";
  }
  o.description = d.str();
  return o;
}

GreenBoxSummary RunGreenBoxTrials(const GreenBoxTrialOptions& o, std::ostream& progress) {
  return GreenBoxExperiment(o).RunSummary(progress);
}

nlohmann::json SummaryJson(const GreenBoxSummary& s, const GreenBoxTrialOptions& o) {
  return {{"schema_version", 1},
          {"git_revision", kGitRevision},
          {"scenario", o.scenario},
          {"seed", o.seed},
          {"policy", o.policy},
          {"trials", s.score.trials},
          {"present_trials", s.score.present},
          {"max_depth", o.search.max_depth},
          {"max_prob", o.search.max_prob},
          {"min_prob", o.search.min_prob},
          {"success_rate", s.score.success_rate},
          {"false_found", s.score.false_positives},
          {"false_absent", s.score.missed},
          {"trial_errors", s.score.trial_errors},
          {"lost_views", s.score.lost_views},
          {"snapshots_present_median", s.score.snapshots_present_median},
          {"snapshots_present_max", s.score.snapshots_present_max},
          {"snapshots_absent_max", s.score.snapshots_absent_max},
          {"error_mm_median", s.score.error_mm_median},
          {"error_mm_p95", s.score.error_mm_p95},
          {"wall_s_per_trial", s.score.wall_s_per_trial},
          {"travel_m_per_trial", s.travel_m_per_trial}};
}

std::string FormatSummary(const GreenBoxSummary& s, const GreenBoxTrialOptions& o) {
  std::ostringstream os;
  char line[256];
  os << o.scenario << ": " << s.score.trials << " trials (" << s.score.present << " with the box), policy " << o.policy
     << ", MAXDEPTH " << o.search.max_depth << ", MaxProb " << o.search.max_prob << ", MinProb " << o.search.min_prob
     << ", seed " << o.seed << "\n";
  auto row = [&](const char* name, double value, const char* paper) {
    std::snprintf(line, sizeof line, "  %-28s %10.3f   %s\n", name, value, paper);
    os << line;
  };
  row("success rate", s.score.success_rate, "");
  row("false FOUND", s.score.false_positives, "");
  row("false absent", s.score.missed, "");
  row("trials ended by an error", s.score.trial_errors, "");
  row("views lost (frame, detector)", s.score.lost_views, "");
  row("snapshots present, median", s.score.snapshots_present_median, "(paper 15)");
  row("snapshots present, worst", s.score.snapshots_present_max, "(paper 21)");
  row("snapshots absent, worst", s.score.snapshots_absent_max, "(paper 6)");
  row("localization error mm, median", s.score.error_mm_median, "(paper ~10)");
  row("localization error mm, p95", s.score.error_mm_p95, "");
  row("arm travel m per trial", s.travel_m_per_trial, "");
  row("wall s per trial", s.score.wall_s_per_trial, "");
  return os.str();
}

}  // namespace seeksim::scenarios
