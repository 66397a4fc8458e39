#include "scenarios/trials/robustness.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenarios/experiments/build_info.h"
#include "scenarios/experiments/detection_scenario.h"
#include "scenarios/trials/detection_trials.h"
#include "scenarios/experiments/green_box_scenario.h"
#include "scenarios/trials/green_box_trials.h"
#include "scenarios/experiments/scenario_file.h"
#include "scenarios/experiments/statistics.h"
#include "sim/check.h"
#include "sim/frame_io.h"

namespace seeksim::scenarios {
namespace {

RobustnessLevel GreenBoxLevel(GreenBoxTrialOptions o, const std::string& fault, double level) {
  o.view.faults.Set(fault, level, "--fault " + fault);
  o.out_dir.clear();
  std::ostringstream quiet;
  const GreenBoxSummary s = RunGreenBoxTrials(o, quiet);
  RobustnessLevel r{level, s.trials, s.success_rate, 0, s.error_mm_median, s.trial_errors, s.lost_views};
  for (const GreenBoxTrial& t : s.runs) r.snapshots_mean += static_cast<double>(t.result.snapshots) / s.trials;
  return r;
}

RobustnessLevel DetectionLevel(DetectionScenario d, const std::string& fault, double level) {
  d.faults.Set(fault, level, "--fault " + fault);
  std::ostringstream quiet;
  const DetectionSummary s = RunDetectionTrials(d, quiet);
  return {level, s.trials, s.success_rate, s.views_mean, s.error_mm_median, s.trial_errors, s.lost_views};
}

}  // namespace

RobustnessReport RunRobustness(const RobustnessOptions& o, std::ostream& progress) {
  SEEKSIM_THROW_UNLESS(!o.faults.empty(), "robustness: give at least one --fault NAME=LEVELS");
  SEEKSIM_THROW_UNLESS(o.trials >= 0, "robustness: --trials = " << o.trials << " must be >= 1");
  for (const SweptParameter& f : o.faults) {
    sim::FaultOptions check;
    for (double v : f.values) check.Set(f.name, v, "--fault " + f.name);
  }
  const ScenarioFile file = OpenScenario(o.scenario);
  RobustnessReport report;
  report.scenario = file.name;
  report.kind = file.kind;
  std::optional<GreenBoxTrialOptions> box;
  std::optional<DetectionScenario> detection;
  if (file.kind == "green_box") {
    box = LoadGreenBoxScenario(file.file);
    if (o.trials > 0) box->trials = o.trials;
    if (!o.model_dir.empty()) box->model_dir = o.model_dir;
    report.seed = box->seed;
    report.trials = box->trials;
  } else if (file.kind == "detection") {
    detection = LoadDetectionScenario(file.file);
    if (o.trials > 0) detection->trials = o.trials;
    report.seed = detection->seed;
    report.trials = detection->trials;
  } else {
    SEEKSIM_THROW(file.file << ": robustness runs green_box and detection scenarios, not kind '" << file.kind << "'");
  }
  for (const SweptParameter& f : o.faults) {
    RobustnessCurve curve;
    curve.fault = f.name;
    bool holding = true, holding_relative = true;
    for (double level : f.values) {
      const RobustnessLevel r = box ? GreenBoxLevel(*box, f.name, level) : DetectionLevel(*detection, f.name, level);
      holding = holding && r.success_rate >= 0.9;
      if (holding) curve.last_level_at_90 = level;
      const double first = curve.levels.empty() ? r.success_rate : curve.levels.front().success_rate;
      holding_relative = holding_relative && r.success_rate >= 0.9 * first;
      if (holding_relative) curve.last_level_at_90_of_first = level;
      progress << "  " << f.name << " = " << level << ": success " << r.success_rate << ", snapshots "
               << r.snapshots_mean << ", errors " << r.trial_errors << ", lost views " << r.lost_views << "\n"
               << std::flush;
      curve.levels.push_back(r);
    }
    report.curves.push_back(std::move(curve));
  }
  return report;
}

std::string FormatRobustness(const RobustnessReport& r) {
  std::ostringstream os;
  os << r.scenario << " (" << r.kind << "): " << r.trials << " trials per level, seed " << r.seed << "\n";
  char line[200];
  std::snprintf(line, sizeof line, "  %-20s %8s %9s %10s %10s %8s %6s\n", "fault", "level", "success", "snapshots",
                "error mm", "errors", "lost");
  os << line;
  for (const RobustnessCurve& c : r.curves) {
    for (const RobustnessLevel& l : c.levels) {
      std::snprintf(line, sizeof line, "  %-20s %8.3g %9.3f %10.2f %10.2f %8d %6d\n", c.fault.c_str(), l.level,
                    l.success_rate, l.snapshots_mean, l.error_mm_median, l.trial_errors, l.lost_views);
      os << line;
    }
    os << "  " << c.fault << ": success stays >= 90% up to level ";
    if (c.last_level_at_90) {
      os << *c.last_level_at_90 << "\n";
    } else {
      os << "(none: below 90% at the first level)\n";
    }
    if (c.last_level_at_90_of_first) {
      os << "  " << c.fault << ": success stays >= 90% of the first level's up to level " << *c.last_level_at_90_of_first << "\n";
    }
  }
  return os.str();
}

nlohmann::json RobustnessJson(const RobustnessReport& r) {
  nlohmann::json faults = nlohmann::json::array();
  for (const RobustnessCurve& c : r.curves) {
    nlohmann::json levels = nlohmann::json::array();
    for (const RobustnessLevel& l : c.levels) {
      levels.push_back({{"level", l.level}, {"trials", l.trials}, {"success_rate", l.success_rate},
                        {"snapshots_mean", l.snapshots_mean}, {"error_mm_median", l.error_mm_median},
                        {"trial_errors", l.trial_errors}, {"lost_views", l.lost_views}});
    }
    faults.push_back({{"fault", c.fault}, {"levels", levels},
                      {"last_level_at_90", c.last_level_at_90 ? nlohmann::json(*c.last_level_at_90) : nlohmann::json()},
                      {"last_level_at_90_of_first",
                       c.last_level_at_90_of_first ? nlohmann::json(*c.last_level_at_90_of_first) : nlohmann::json()}});
  }
  return {{"schema_version", 1}, {"git_revision", kGitRevision}, {"scenario", r.scenario}, {"kind", r.kind},
          {"seed", r.seed}, {"trials", r.trials}, {"faults", faults}};
}


}  // namespace seeksim::scenarios
