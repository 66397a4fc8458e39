#include "scenarios/trials/green_box_trials.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "scenarios/experiments/build_info.h"
#include "scenarios/trials/green_box_experiment.h"

namespace seeksim::scenarios {

bool DeclaredFound(const GreenBoxTrial& t) {
  return t.error.empty() && t.result.declared_present() && t.result.location.has_value();
}

void ScoreGreenBoxTrial(GreenBoxTrial& t, const Eigen::Vector3d& box_B, double box_yaw, double success_error_mm) {
  const bool declared = DeclaredFound(t);
  if (t.error.empty() && t.present && declared) {
    t.error_mm = 1000 * (t.result.location->centre_B - box_B).norm();
    t.yaw_error_deg = std::abs(std::remainder(t.result.location->yaw - box_yaw, M_PI)) * 180 / M_PI;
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
    if (t.present && declared) d << ", error " << t.error_mm << " mm, yaw " << t.yaw_error_deg << " deg";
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
          {"error3d_mm_median", s.score.error_mm_median},
          {"error3d_mm_p95", s.score.error_mm_p95},
          {"yaw_error_deg_median", s.yaw_error_deg_median},
          {"yaw_error_deg_p95", s.yaw_error_deg_p95},
          {"camera_sensor", CameraSensorName(o.view.sensor)},
          {"region_prior", planner::RegionPriorName(o.search.region_prior)},
          {"reject", planner::RejectName(o.search.reject)},
          {"found_at_max_depth", o.search.found_at_max_depth},
          {"best_found_min_prob", o.search.best_found_min_prob},
          {"sensor_order", o.view.ordered_sensors},
          {"initial_split", {o.search.initial_rows, o.search.initial_cols}},
          {"wall_s_per_trial", s.score.wall_s_per_trial},
          {"travel_m_per_trial", s.travel_m_per_trial}};
}

std::string FormatSummary(const GreenBoxSummary& s, const GreenBoxTrialOptions& o) {
  std::ostringstream os;
  char line[256];
  os << o.scenario << ": " << s.score.trials << " trials (" << s.score.present << " with the box), policy " << o.policy
     << ", MAXDEPTH " << o.search.max_depth << ", MaxProb " << o.search.max_prob << ", MinProb " << o.search.min_prob
     << ", seed " << o.seed << "\n  camera " << CameraSensorName(o.view.sensor) << ", initial split " << o.search.initial_rows
     << " x " << o.search.initial_cols << ", region prior " << planner::RegionPriorName(o.search.region_prior) << ", reject "
     << planner::RejectName(o.search.reject) << ", FOUND at MAXDEPTH " << (o.search.found_at_max_depth ? "yes" : "no")
     << "\n";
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
  row("3D error mm, median", s.score.error_mm_median, "(paper ~10)");
  row("3D error mm, p95", s.score.error_mm_p95, "");
  row("yaw error deg, median", s.yaw_error_deg_median, "");
  row("yaw error deg, p95", s.yaw_error_deg_p95, "");
  row("arm travel m per trial", s.travel_m_per_trial, "");
  row("wall s per trial", s.score.wall_s_per_trial, "");
  return os.str();
}

}  // namespace seeksim::scenarios
