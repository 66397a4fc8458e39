#include "scenarios/trials/green_box_trials.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <sstream>

#include "scenarios/experiments/build_info.h"
#include "scenarios/experiments/statistics.h"
#include "scenarios/setup/green_box_setup.h"
#include "scenarios/trials/arm_region_analyzer.h"
#include "sim/check.h"
#include "sim/frame_io.h"

namespace seeksim::scenarios {

GreenBoxSummary RunGreenBoxTrials(const GreenBoxTrialOptions& o, std::ostream& progress) {
  SEEKSIM_THROW_UNLESS(o.trials >= 1, "--trials = " << o.trials << " must be >= 1");
  SEEKSIM_THROW_UNLESS(o.absent_rate >= 0 && o.absent_rate <= 1, "--absent-rate = " << o.absent_rate << " must be in [0, 1]");
  o.search.Validate();
  const detector::fusion::FusionDetector detector(detector::fusion::FusionModel::Load(o.model_dir));
  std::unique_ptr<planner::SearchPolicy> policy = planner::MakeSearchPolicy(o.policy);
  GreenBoxScene scene = GreenBoxScene::Load();
  if (!o.out_dir.empty()) std::filesystem::create_directories(o.out_dir);

  GreenBoxSummary summary;
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<double> snapshots_present, snapshots_absent, errors, walls, travel;
  for (int i = 0; i < o.trials; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    GreenBoxTrial trial;
    trial.index = i;
    const std::uint64_t trial_seed = rng();
    std::mt19937_64 trial_rng(trial_seed);
    trial.present = unit(rng) >= o.absent_rate;
    try {
      trial.layout = SetUpGreenBoxTrial(scene, o, i, trial.present, trial_rng);
      trial.truth = trial.layout.box;
      trial.luminosity = trial.layout.luminosity;
      ViewOptions view = o.view;
      view.seed = trial_seed;
      view.light_scale *= trial.luminosity;
      planner::SearchOptions search = o.search;
      search.seed = trial_seed;
      ArmRegionAnalyzer analyzer(*scene.world, *scene.arm, *scene.renderer, detector,
                                          o.search.workspace.floor_z, view);
      trial.result = policy->Run(analyzer, search);
    } catch (const std::exception& e) {
      // A trial that fails (the simulation went unstable, a view could not be made) is an outcome
      // of the experiment, recorded with its reason; the other trials go on.
      trial.error = e.what();
      trial.result = planner::SearchResult{};
      trial.result.message = trial.error;
    }
    const bool declared = trial.error.empty() && trial.result.declared_present() && trial.result.location.has_value();
    if (!trial.error.empty()) {
      ++summary.trial_errors;
    } else if (trial.present && declared) {
      // Scoring only: the true centre from the simulator.
      trial.error_mm = 1000 * (trial.result.location->centre_B.head<2>() - scene.BoxCentre().head<2>()).norm();
      trial.success = trial.error_mm <= o.success_error_mm;
      errors.push_back(trial.error_mm);
    } else {
      trial.success = !trial.present && !declared;
    }
    summary.lost_views += trial.result.lost_views;
    if (trial.error.empty() && !trial.present && declared) ++summary.false_found;
    if (trial.error.empty() && trial.present && !declared) ++summary.false_absent;
    (trial.present ? snapshots_present : snapshots_absent).push_back(trial.result.snapshots);
    trial.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    walls.push_back(trial.wall_s);
    travel.push_back(trial.result.travel_m);
    summary.present += trial.present;
    summary.success_rate += trial.success;
    if (!o.out_dir.empty()) {
      char name[64];
      std::snprintf(name, sizeof name, "trial_%04d.json", i);
      nlohmann::json j = TrialJson(trial);
      j["seed"] = trial_seed;
      sim::WriteTextAtomically(j.dump(2) + "\n", (std::filesystem::path(o.out_dir) / name).string());
    }
    progress << "trial " << i + 1 << "/" << o.trials << ": " << (trial.present ? "present" : "absent") << ", ";
    if (!trial.error.empty()) {
      progress << "ERROR " << trial.error;
    } else {
      progress << planner::SearchStatusName(trial.result.status) << " after " << trial.result.snapshots << " snapshots";
      if (trial.present && declared) progress << ", error " << trial.error_mm << " mm";
    }
    progress << (trial.success ? "" : "  FAIL") << " (" << trial.wall_s << " s)\n";
    summary.runs.push_back(std::move(trial));
  }
  summary.trials = o.trials;
  summary.success_rate /= o.trials;
  summary.snapshots_present_median = Quantile(snapshots_present, 0.5);
  summary.snapshots_present_max = snapshots_present.empty() ? 0 : *std::max_element(snapshots_present.begin(), snapshots_present.end());
  summary.snapshots_absent_max = snapshots_absent.empty() ? 0 : *std::max_element(snapshots_absent.begin(), snapshots_absent.end());
  summary.error_mm_median = Quantile(errors, 0.5);
  summary.error_mm_p95 = Quantile(errors, 0.95);
  double wall = 0, path = 0;
  for (double w : walls) wall += w;
  for (double t : travel) path += t;
  summary.wall_s_per_trial = wall / o.trials;
  summary.travel_m_per_trial = path / o.trials;
  return summary;
}

nlohmann::json TrialJson(const GreenBoxTrial& t) {
  nlohmann::json j;
  j["index"] = t.index;
  j["present"] = t.present;
  if (t.present) j["truth"] = {{"x", t.truth.x()}, {"y", t.truth.y()}, {"yaw", t.truth.z()}};
  j["luminosity"] = t.luminosity;
  nlohmann::json layout = {{"clutter", t.layout.clutter}, {"box_colour", sim::VectorJson(t.layout.colour)}};
  if (t.layout.distractor) layout["distractor"] = {t.layout.distractor->x(), t.layout.distractor->y()};
  if (t.layout.occluder) layout["occluder"] = sim::VectorJson(*t.layout.occluder);
  j["layout"] = layout;
  if (!t.error.empty()) j["error"] = t.error;
  j["status"] = t.error.empty() ? planner::SearchStatusName(t.result.status) : "error";
  j["message"] = t.result.message;
  j["probability"] = t.result.probability;
  j["snapshots"] = t.result.snapshots;
  j["lost_views"] = t.result.lost_views;
  j["refine_snapshots"] = t.result.refine_snapshots;
  j["sim_time_s"] = t.result.time_s;
  j["travel_m"] = t.result.travel_m;
  j["success"] = t.success;
  j["wall_s"] = t.wall_s;
  if (t.result.location) {
    const auto& l = *t.result.location;
    j["estimate"] = {{"x", l.centre_B.x()}, {"y", l.centre_B.y()}, {"z", l.centre_B.z()}, {"yaw", l.yaw},
                     {"from_depth", l.from_depth}, {"triangle_distance_m", l.triangle_distance}};
    nlohmann::json corners = nlohmann::json::array();
    for (const auto& c : l.corners_B) corners.push_back(sim::VectorJson(c));
    j["estimate"]["corners_B"] = corners;
    if (t.present) j["error_mm"] = t.error_mm;
  }
  j["steps"] = nlohmann::json::array();
  for (const planner::SearchStep& s : t.result.steps) {
    j["steps"].push_back({{"x", s.region.centre.x()}, {"y", s.region.centre.y()}, {"half", s.region.half},
                          {"depth", s.region.depth}, {"outcome", planner::RegionOutcomeName(s.outcome)},
                          {"probability", s.probability}, {"message", s.message}});
  }
  return j;
}

GreenBoxTrial TrialFromJson(const nlohmann::json& j, const std::string& source) {
  try {
    GreenBoxTrial t;
    t.index = j.at("index");
    t.present = j.at("present");
    if (t.present) t.truth = Eigen::Vector3d(j.at("truth").at("x"), j.at("truth").at("y"), j.at("truth").at("yaw"));
    t.luminosity = j.value("luminosity", 1.0);
    t.layout.present = t.present;
    t.layout.box = t.truth;
    if (j.contains("layout")) {
      const nlohmann::json& l = j["layout"];
      t.layout.clutter = l.value("clutter", true);
      if (l.contains("box_colour")) t.layout.colour = Eigen::Vector3d(l["box_colour"][0], l["box_colour"][1], l["box_colour"][2]);
      if (l.contains("distractor")) t.layout.distractor = Eigen::Vector2d(l["distractor"][0], l["distractor"][1]);
      if (l.contains("occluder")) t.layout.occluder = Eigen::Vector3d(l["occluder"][0], l["occluder"][1], l["occluder"][2]);
    }
    t.error = j.value("error", "");
    const std::string status = j.at("status");
    for (planner::SearchStatus s : {planner::SearchStatus::kFound, planner::SearchStatus::kBestFound,
                                    planner::SearchStatus::kAbsent, planner::SearchStatus::kBudgetExhausted}) {
      if (status == planner::SearchStatusName(s)) t.result.status = s;
    }
    t.result.probability = j.at("probability");
    t.result.snapshots = j.at("snapshots");
    t.result.travel_m = j.at("travel_m");
    t.success = j.at("success");
    t.error_mm = j.value("error_mm", 0.0);
    t.wall_s = j.value("wall_s", 0.0);
    if (j.contains("estimate")) {
      detector::fusion::BoxEstimate e;
      e.centre_B = Eigen::Vector3d(j["estimate"].at("x"), j["estimate"].at("y"), j["estimate"].at("z"));
      e.yaw = j["estimate"].at("yaw");
      t.result.location = e;
    }
    for (const nlohmann::json& s : j.at("steps")) {
      planner::SearchStep step;
      step.region.centre = Eigen::Vector2d(s.at("x"), s.at("y"));
      step.region.half = s.at("half");
      step.region.depth = s.at("depth");
      step.probability = s.at("probability");
      const std::string outcome = s.at("outcome");
      for (planner::RegionOutcome o : {planner::RegionOutcome::kFound, planner::RegionOutcome::kRejected,
                                       planner::RegionOutcome::kLikely, planner::RegionOutcome::kUnknown,
                                       planner::RegionOutcome::kUnreachable}) {
        if (outcome == planner::RegionOutcomeName(o)) step.outcome = o;
      }
      t.result.steps.push_back(step);
    }
    return t;
  } catch (const nlohmann::json::exception& e) {
    SEEKSIM_THROW(source << ": not a trial of seeksim run: " << e.what());
  }
}

nlohmann::json SummaryJson(const GreenBoxSummary& s, const GreenBoxTrialOptions& o) {
  return {{"schema_version", 1},
          {"git_revision", kGitRevision},
          {"scenario", o.scenario},
          {"seed", o.seed},
          {"policy", o.policy},
          {"trials", s.trials},
          {"present_trials", s.present},
          {"max_depth", o.search.max_depth},
          {"max_prob", o.search.max_prob},
          {"min_prob", o.search.min_prob},
          {"success_rate", s.success_rate},
          {"false_found", s.false_found},
          {"false_absent", s.false_absent},
          {"trial_errors", s.trial_errors},
          {"lost_views", s.lost_views},
          {"snapshots_present_median", s.snapshots_present_median},
          {"snapshots_present_max", s.snapshots_present_max},
          {"snapshots_absent_max", s.snapshots_absent_max},
          {"error_mm_median", s.error_mm_median},
          {"error_mm_p95", s.error_mm_p95},
          {"wall_s_per_trial", s.wall_s_per_trial},
          {"travel_m_per_trial", s.travel_m_per_trial}};
}

std::string FormatSummary(const GreenBoxSummary& s, const GreenBoxTrialOptions& o) {
  std::ostringstream os;
  char line[256];
  os << o.scenario << ": " << s.trials << " trials (" << s.present << " with the box), policy " << o.policy
     << ", MAXDEPTH " << o.search.max_depth << ", MaxProb " << o.search.max_prob << ", MinProb " << o.search.min_prob
     << ", seed " << o.seed << "\n";
  auto row = [&](const char* name, double value, const char* paper) {
    std::snprintf(line, sizeof line, "  %-28s %10.3f   %s\n", name, value, paper);
    os << line;
  };
  row("success rate", s.success_rate, "");
  row("false FOUND", s.false_found, "");
  row("false absent", s.false_absent, "");
  row("trials ended by an error", s.trial_errors, "");
  row("views lost (frame, detector)", s.lost_views, "");
  row("snapshots present, median", s.snapshots_present_median, "(paper 15)");
  row("snapshots present, worst", s.snapshots_present_max, "(paper 21)");
  row("snapshots absent, worst", s.snapshots_absent_max, "(paper 6)");
  row("localization error mm, median", s.error_mm_median, "(paper ~10)");
  row("localization error mm, p95", s.error_mm_p95, "");
  row("arm travel m per trial", s.travel_m_per_trial, "");
  row("wall s per trial", s.wall_s_per_trial, "");
  return os.str();
}

}  // namespace seeksim::scenarios
