#include "scenarios/trials/robustness.h"

#include <cstdio>
#include <sstream>

#include "scenarios/experiments/build_info.h"
#include "sim/check.h"

namespace seeksim::scenarios {

RobustnessReport RunRobustness(Experiment& experiment, const std::vector<SweptParameter>& faults, std::ostream& progress) {
  SEEKSIM_THROW_UNLESS(!faults.empty(), "robustness: give at least one --fault NAME=LEVELS");
  sim::FaultOptions* injected = experiment.faults();
  SEEKSIM_THROW_UNLESS(injected, experiment.name() << ": robustness runs experiments that inject faults, not kind '"
                                                    << experiment.kind() << "'");
  for (const SweptParameter& f : faults) {
    sim::FaultOptions check;
    for (double v : f.values) check.Set(f.name, v, "--fault " + f.name);
  }
  RobustnessReport report;
  report.scenario = experiment.name();
  report.kind = experiment.kind();
  report.seed = experiment.seed();
  report.trials = experiment.trials();
  const sim::FaultOptions scenario_faults = *injected;
  for (const SweptParameter& f : faults) {
    RobustnessCurve curve;
    curve.fault = f.name;
    bool holding = true, holding_relative = true;
    for (double level : f.values) {
      // One fault at a time; the others as the scenario sets them.
      *injected = scenario_faults;
      injected->Set(f.name, level, "--fault " + f.name);
      std::ostringstream quiet;
      const RobustnessLevel r{level, experiment.Run(quiet).score};
      holding = holding && r.score.success_rate >= 0.9;
      if (holding) curve.last_level_at_90 = level;
      const double first = curve.levels.empty() ? r.score.success_rate : curve.levels.front().score.success_rate;
      holding_relative = holding_relative && r.score.success_rate >= 0.9 * first;
      if (holding_relative) curve.last_level_at_90_of_first = level;
      progress << "  " << f.name << " = " << level << ": success " << r.score.success_rate << ", snapshots "
               << r.score.snapshots_mean << ", errors " << r.score.trial_errors << ", lost views " << r.score.lost_views
               << "\n"
               << std::flush;
      curve.levels.push_back(r);
    }
    report.curves.push_back(std::move(curve));
  }
  *injected = scenario_faults;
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
                    l.score.success_rate, l.score.snapshots_mean, l.score.error_mm_median, l.score.trial_errors, l.score.lost_views);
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
      levels.push_back({{"level", l.level}, {"trials", l.score.trials}, {"success_rate", l.score.success_rate},
                        {"snapshots_mean", l.score.snapshots_mean}, {"error_mm_median", l.score.error_mm_median},
                        {"trial_errors", l.score.trial_errors}, {"lost_views", l.score.lost_views}});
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
