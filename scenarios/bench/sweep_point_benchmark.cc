#include "scenarios/bench/sweep_point_benchmark.h"

#include <chrono>
#include <cstdio>
#include <sstream>

#include "detector/fusion/fusion_detector.h"
#include "scenarios/bench/render_benchmark.h"
#include "scenarios/experiments/build_info.h"
#include "scenarios/experiments/green_box_scenario.h"
#include "scenarios/trials/green_box_experiment.h"
#include "scenarios/trials/green_box_trials.h"
#include "sim/stopwatch.h"

namespace seeksim::scenarios {

namespace {

double DetectionMsPerSnapshot(const std::vector<GreenBoxTrial>& runs, int* snapshots) {
  double seconds = 0;
  *snapshots = 0;
  for (const GreenBoxTrial& t : runs) seconds += t.detection_s, *snapshots += t.result.snapshots;
  return *snapshots > 0 ? 1000 * seconds / *snapshots : 0;
}

// What a trial decided, compared exactly: any skipped evidence that changed a decision shows.
bool SameOutcome(const GreenBoxTrial& a, const GreenBoxTrial& b) {
  if (a.result.status != b.result.status || a.result.snapshots != b.result.snapshots || a.success != b.success ||
      a.error != b.error || a.result.steps.size() != b.result.steps.size() || a.result.location.has_value() != b.result.location.has_value()) {
    return false;
  }
  for (size_t i = 0; i < a.result.steps.size(); ++i) {
    if (a.result.steps[i].outcome != b.result.steps[i].outcome) return false;
  }
  return !a.result.location || a.result.location->centre_B == b.result.location->centre_B;
}

}  // namespace

SweepPointBenchmarkResult RunSweepPointBenchmark(const SweepPointBenchmarkOptions& o) {
  GreenBoxTrialOptions t = LoadGreenBoxScenario(o.scenario);
  t.trials = o.trials;
  if (!o.model_dir.empty()) t.model_dir = o.model_dir;
  SweepPointBenchmarkResult r;
  r.trials = o.trials;
  r.bare_render_ms_before = BareRenderMs("st12_green_box", t.view.width, t.view.height);
  std::ostringstream quiet;
  // The first run after a build trains its detector (minutes): that is not the sweep point's time.
  const auto trained = std::chrono::steady_clock::now();
  t.model_dir = GreenBoxModelDir(t, quiet);
  r.training_s = sim::SecondsSince(trained);
  r.sensor_order = detector::fusion::FusionModel::Load(t.model_dir).sensor_order.Names();
  // The trials with the sensor order and the same trials with every sensor read on every candidate
  // (the baseline) take turns, trial by trial, so that both see the same machine.
  GreenBoxTrialOptions every_sensor = t;
  t.view.ordered_sensors = true;
  every_sensor.view.ordered_sensors = false;
  GreenBoxExperiment ordered(t), all(every_sensor);
  std::vector<GreenBoxTrial> runs, all_runs;
  for (int i = 0; i < o.trials; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    runs.push_back(ordered.RunGreenBoxTrial(i));
    r.wall_s += sim::SecondsSince(t0);
    t0 = std::chrono::steady_clock::now();
    all_runs.push_back(all.RunGreenBoxTrial(i));
    r.all_sensors_wall_s += sim::SecondsSince(t0);
  }
  r.bare_render_ms_after = BareRenderMs("st12_green_box", t.view.width, t.view.height);
  r.bare_render_ms = 0.5 * (r.bare_render_ms_before + r.bare_render_ms_after);
  for (const GreenBoxTrial& trial : runs) r.settled_early += trial.settled_early;
  r.detection_ms_per_snapshot = DetectionMsPerSnapshot(runs, &r.snapshots);
  r.ratio_to_bare = r.snapshots > 0 ? r.wall_s / (r.snapshots * r.bare_render_ms / 1000) : 0;
  r.goal_met = r.wall_s < r.goal_s;
  r.all_sensors_detection_ms_per_snapshot = DetectionMsPerSnapshot(all_runs, &r.all_sensors_snapshots);
  r.sensor_time_ratio = r.all_sensors_detection_ms_per_snapshot > 0
                            ? r.detection_ms_per_snapshot / r.all_sensors_detection_ms_per_snapshot : 0;
  for (size_t i = 0; i < runs.size(); ++i) r.trials_differing += !SameOutcome(runs[i], all_runs[i]);
  r.outcomes_identical = r.trials_differing == 0;
  return r;
}

std::string FormatSweepPointBenchmark(const SweepPointBenchmarkResult& r) {
  char s[1400];
  std::snprintf(s, sizeof s,
                "one sweep point: %d green-box trials, %d snapshots\n  %-44s %8.1f s   (goal < %.0f s: %s)\n"
                "  %-44s %8.1f s   (%.2f ms a frame before the trials, %.2f after)\n  %-44s %8.2f   (goal <= 3)\n"
                "  %-44s %8.1f s   (not in the wall time)\n"
                "sensor order %s: %d looks settled early\n"
                "  %-44s %8.2f ms\n  %-44s %8.2f ms   (%d snapshots, wall %.1f s)\n  %-44s %8.3f   (goal <= 0.6)\n"
                "  %-44s %8s   (%d trials differ)\n",
                r.trials, r.snapshots, "wall time", r.wall_s, r.goal_s, r.goal_met ? "met" : "NOT met",
                "bare render of as many snapshots", r.snapshots * r.bare_render_ms / 1000, r.bare_render_ms_before,
                r.bare_render_ms_after, "ratio (wall / bare)",
                r.ratio_to_bare, "detector training or cache load", r.training_s, r.sensor_order.c_str(), r.settled_early,
                "detection per snapshot, sensor order", r.detection_ms_per_snapshot,
                "detection per snapshot, every sensor", r.all_sensors_detection_ms_per_snapshot, r.all_sensors_snapshots,
                r.all_sensors_wall_s, "sensor time ratio (ordered / every sensor)", r.sensor_time_ratio,
                "outcomes identical", r.outcomes_identical ? "yes" : "NO", r.trials_differing);
  return s;
}

nlohmann::json SweepPointBenchmarkJson(const SweepPointBenchmarkResult& r) {
  return {{"schema_version", 3}, {"git_revision", kGitRevision}, {"trials", r.trials}, {"snapshots", r.snapshots},
          {"wall_s", r.wall_s}, {"bare_render_ms", r.bare_render_ms},
          {"bare_render_ms_before", r.bare_render_ms_before}, {"bare_render_ms_after", r.bare_render_ms_after}, {"ratio", r.ratio_to_bare},
          {"goal_s", r.goal_s}, {"goal_met", r.goal_met}, {"training_s", r.training_s},
          {"sensor_order", r.sensor_order}, {"settled_early", r.settled_early},
          {"detection_ms_per_snapshot", r.detection_ms_per_snapshot},
          {"all_sensors_detection_ms_per_snapshot", r.all_sensors_detection_ms_per_snapshot},
          {"all_sensors_snapshots", r.all_sensors_snapshots}, {"all_sensors_wall_s", r.all_sensors_wall_s},
          {"sensor_time_ratio", r.sensor_time_ratio}, {"outcomes_identical", r.outcomes_identical},
          {"trials_differing", r.trials_differing}};
}

}  // namespace seeksim::scenarios
