#include "scenarios/trials/comparison.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "detector/fusion/detector_profile.h"
#include "planner/search_options.h"
#include "scenarios/experiments/scenario_file.h"
#include "scenarios/trials/green_box_trials.h"
#include "sim/check.h"
#include "sim/yaml_fields.h"

namespace seeksim::scenarios {
namespace {

// The scenario file a profile names.
std::string ProfileFile(const std::string& profile) {
  if (profile == "paper") return "st12_paper";
  if (profile == "seeksim") return "st12_green_box";
  return profile;
}

GreenBoxTrialOptions ApplyProfile(GreenBoxTrialOptions o, const std::string& profile) {
  const ScenarioFile f = OpenScenario(ProfileFile(profile), "green_box");
  // The whole file is checked as a scenario; only the fields it writes override.
  const GreenBoxTrialOptions p = GreenBoxScenarioFromYaml(f.root, f.file);
  if (f.root["detector"]) o.detector = p.detector;
  if (f.root["model"]) o.model_dir = p.model_dir;
  if (const YAML::Node s = f.root["search"]) {
    try {
      ReadGreenBoxSearch(s, f.file, o);
    } catch (const Error& e) {
      SEEKSIM_THROW(e.what() << " (profile " << f.file << " on scenario " << o.scenario << ")");
    }
  }
  return o;
}

}  // namespace

std::string ProfileLabel(const std::string& profile) {
  if (profile == "paper" || profile == "seeksim") return profile;
  return std::filesystem::path(profile).stem().string();
}

GreenBoxTrialOptions WithProfile(GreenBoxTrialOptions o, const std::string& profile) {
  try {
    return ApplyProfile(std::move(o), profile);
  } catch (const Error& e) {
    SEEKSIM_THROW("profile '" << profile << "': " << e.what());
  }
}

ComparisonReport RunComparison(const std::vector<std::string>& scenarios, const std::vector<std::string>& profiles, int trials,
                               std::ostream& progress) {
  SEEKSIM_THROW_UNLESS(!scenarios.empty(), "compare: give at least one scenario (--scenarios S1,S2,...)");
  SEEKSIM_THROW_UNLESS(!profiles.empty(), "compare: give at least one profile (--profiles paper,seeksim,FILE,...)");
  ComparisonReport report{scenarios, profiles, trials, {}};
  // Every scenario and profile is read before the first trial runs.
  std::vector<std::vector<GreenBoxTrialOptions>> runs;
  for (const std::string& s : scenarios) {
    GreenBoxTrialOptions scenario = LoadGreenBoxScenario(s);
    if (trials > 0) scenario.trials = trials;
    runs.emplace_back();
    for (const std::string& p : profiles) runs.back().push_back(WithProfile(scenario, p));
  }
  for (size_t i = 0; i < scenarios.size(); ++i) {
    for (size_t k = 0; k < profiles.size(); ++k) {
      const GreenBoxTrialOptions& o = runs[i][k];
      progress << o.scenario << " as " << ProfileLabel(profiles[k]) << " (" << o.trials << " trials, seed " << o.seed << ")\n"
               << std::flush;
      std::ostringstream trial_log;
      const GreenBoxSummary s = RunGreenBoxTrials(o, trial_log);
      ComparisonRow row;
      row.scenario = o.scenario;
      row.profile = ProfileLabel(profiles[k]);
      row.detector = detector::fusion::ProfileName(o.detector);
      row.score = s.score;
      row.false_found_rate = s.score.trials > 0 ? static_cast<double>(s.score.false_positives) / s.score.trials : 0;
      row.false_absent_rate = s.score.present > 0 ? static_cast<double>(s.score.missed) / s.score.present : 0;
      row.travel_m_per_trial = s.travel_m_per_trial;
      for (const GreenBoxTrial& t : s.runs) row.layouts.push_back(t.present ? std::optional<Eigen::Vector3d>(t.truth) : std::nullopt);
      progress << "  success " << row.score.success_rate << ", false FOUND " << row.score.false_positives << ", false absent "
               << row.score.missed << ", snapshots present median " << row.score.snapshots_present_median << "\n"
               << std::flush;
      // Paired: the same seed lays out the same trials whatever judges them.
      if (k > 0) {
        const ComparisonRow& first = report.rows[report.rows.size() - k];
        SEEKSIM_THROW_UNLESS(first.layouts == row.layouts, "compare: " << o.scenario << " laid out other trials as "
                                                                       << row.profile << " than as " << first.profile
                                                                       << "; the comparison would not be paired");
      }
      report.rows.push_back(std::move(row));
    }
  }
  return report;
}

std::string FormatComparison(const ComparisonReport& r) {
  std::ostringstream os;
  os << "paired comparison: each scenario's trials from its seed, the same layouts for every profile\n";
  char line[320];
  std::snprintf(line, sizeof line, "%-22s %-16s %-8s %6s %8s %8s %8s %13s %11s %11s %10s %10s %8s\n", "scenario", "profile",
                "detector", "trials", "success", "false F", "false A", "snaps present", "snaps worst", "absent max", "3D mm med",
                "3D mm p95", "wall s");
  os << line;
  for (const ComparisonRow& w : r.rows) {
    const Scorecard& s = w.score;
    std::snprintf(line, sizeof line, "%-22s %-16s %-8s %6d %8.3f %8.3f %8.3f %13.1f %11.0f %11.0f %10.2f %10.2f %8.3f\n",
                  w.scenario.c_str(), w.profile.c_str(), w.detector.c_str(), s.trials, s.success_rate, w.false_found_rate,
                  w.false_absent_rate, s.snapshots_present_median, s.snapshots_present_max, s.snapshots_absent_max, s.error_mm_median,
                  s.error_mm_p95, s.wall_s_per_trial);
    os << line;
  }
  os << "false F: false FOUNDs per trial; false A: boxes declared absent per trial with the box\n";
  return os.str();
}

nlohmann::json ComparisonJson(const ComparisonReport& r) {
  nlohmann::json rows = nlohmann::json::array(), seeds = nlohmann::json::object();
  for (const ComparisonRow& w : r.rows) {
    const Scorecard& s = w.score;
    seeds[w.scenario] = s.seed;
    rows.push_back({{"scenario", w.scenario},
                    {"profile", w.profile},
                    {"detector", w.detector},
                    {"trials", s.trials},
                    {"present_trials", s.present},
                    {"success_rate", s.success_rate},
                    {"false_found_rate", w.false_found_rate},
                    {"false_absent_rate", w.false_absent_rate},
                    {"snapshots_present_median", s.snapshots_present_median},
                    {"snapshots_present_max", s.snapshots_present_max},
                    {"snapshots_absent_max", s.snapshots_absent_max},
                    {"error3d_mm_median", s.error_mm_median},
                    {"error3d_mm_p95", s.error_mm_p95},
                    {"wall_s_per_trial", s.wall_s_per_trial},
                    {"travel_m_per_trial", w.travel_m_per_trial}});
  }
  return {{"scenarios", r.scenarios}, {"profiles", r.profiles}, {"paired", true}, {"seeds", seeds}, {"rows", rows}};
}

}  // namespace seeksim::scenarios
