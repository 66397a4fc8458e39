#include "scenarios/trials/detection_trials.h"

#include <cstdio>
#include <sstream>

#include "scenarios/experiments/build_info.h"
#include "scenarios/trials/detection_experiment.h"

namespace seeksim::scenarios {

TrialOutcome DetectionOutcome(const DetectionTrial& t) {
  TrialOutcome o;
  o.index = t.index;
  o.seed = t.seed;
  o.present = t.present;
  o.success = t.success;
  o.false_positives = t.false_positives;
  o.missed = t.missed;
  o.snapshots = t.views;
  o.lost_views = t.lost_views;
  if (t.success && t.present) o.error_mm = t.error_mm;  // none when the target has no position to score
  o.error = t.error;
  o.wall_s = t.wall_s;
  std::ostringstream d;
  d << (t.present ? "present" : "absent") << ", " << t.views << " view(s), " << t.lost_views << " lost, " << t.detections
    << " detection(s)";
  if (!t.error.empty()) d << ", ERROR " << t.error;
  if (t.success && t.present && t.error_mm) d << ", error " << *t.error_mm << " mm";
  o.description = d.str();
  return o;
}

DetectionSummary RunDetectionTrials(const DetectionScenario& s, std::ostream& progress) {
  return DetectionExperiment(s).RunSummary(progress);
}

namespace {

// How many views the true detections needed: the mean, and how many needed more than one (a second look).
struct ViewsToDetect {
  double mean = 0;
  int detections = 0, after_first = 0;
};
ViewsToDetect CountViewsToDetect(const DetectionSummary& r) {
  ViewsToDetect v;
  for (const DetectionTrial& t : r.runs) {
    if (!t.present || !t.success || t.views_to_detect == 0) continue;
    ++v.detections;
    v.after_first += t.views_to_detect > 1;
    v.mean += t.views_to_detect;
  }
  if (v.detections > 0) v.mean /= v.detections;
  return v;
}

}  // namespace

std::string FormatDetectionSummary(const DetectionSummary& r, const DetectionScenario& s) {
  std::ostringstream os;
  os << s.name << ": " << r.score.trials << " trials (" << r.score.present << " with the " << s.target << "), " << s.width << "x"
     << s.height << ", sensor " << s.noise << ", seed " << s.seed << "\n";
  char line[160];
  auto row = [&](const char* name, double value) {
    std::snprintf(line, sizeof line, "  %-30s %10.3f\n", name, value);
    os << line;
  };
  row("success rate", r.score.success_rate);
  row("false positives", r.score.false_positives);
  row("missed targets", r.score.missed);
  row("trials ended by an error", r.score.trial_errors);
  row("views lost (frame, detector)", r.score.lost_views);
  row("views per trial, mean", r.score.snapshots_mean);
  row("views per trial, worst", r.score.snapshots_max);
  const ViewsToDetect v = CountViewsToDetect(r);
  row("views per true detection, mean", v.mean);
  row("true detections after a 2nd look", v.after_first);
  row("position error mm, median", r.score.error_mm_median);
  row("position error mm, p95", r.score.error_mm_p95);
  row("wall s per trial", r.score.wall_s_per_trial);
  return os.str();
}

nlohmann::json DetectionTrialJson(const DetectionTrial& t) {
  nlohmann::json j = {{"index", t.index}, {"present", t.present}, {"views", t.views}, {"lost_views", t.lost_views},
                      {"views_to_detect", t.views_to_detect}, {"detections", t.detections}, {"success", t.success},
                      {"messages", t.messages}};
  if (t.success && t.present && t.error_mm) j["error_mm"] = *t.error_mm;
  if (!t.error.empty()) j["error"] = t.error;
  return j;
}

nlohmann::json DetectionSummaryJson(const DetectionSummary& r, const DetectionScenario& s) {
  nlohmann::json runs = nlohmann::json::array();
  for (const DetectionTrial& t : r.runs) runs.push_back(DetectionTrialJson(t));
  const ViewsToDetect v = CountViewsToDetect(r);
  return {{"schema_version", 1}, {"git_revision", kGitRevision}, {"scenario", s.name}, {"target", s.target},
          {"seed", s.seed}, {"trials", r.score.trials}, {"present_trials", r.score.present}, {"success_rate", r.score.success_rate},
          {"false_positives", r.score.false_positives}, {"missed", r.score.missed}, {"trial_errors", r.score.trial_errors},
          {"lost_views", r.score.lost_views}, {"views_mean", r.score.snapshots_mean}, {"views_max", r.score.snapshots_max},
          {"views_per_detection_mean", v.mean}, {"detections_after_second_look", v.after_first}, {"second_look", s.second_look},
          {"error_mm_median", r.score.error_mm_median}, {"error_mm_p95", r.score.error_mm_p95},
          {"wall_s_per_trial", r.score.wall_s_per_trial}, {"runs", runs}};
}

}  // namespace seeksim::scenarios
