#include "scenarios/bench/generate_benchmark.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "scenarios/experiments/build_info.h"
#include "scenarios/datasets/dataset_generation.h"
#include "scenarios/experiments/green_box_scenario.h"
#include "scenarios/trials/green_box_experiment.h"
#include "scenarios/trials/green_box_trials.h"
#include "scenarios/bench/render_benchmark.h"
#include "sim/check.h"

namespace seeksim::scenarios {
namespace fs = std::filesystem;

GenerateBenchmarkResult RunGenerateBenchmark(const GenerateBenchmarkOptions& o) {
  SEEKSIM_THROW_UNLESS(o.frames >= 4, "bench generate: --frames = " << o.frames << " must be >= 4");
  GenerateBenchmarkResult r;
  r.frames = o.frames;
  r.width = o.width;
  r.height = o.height;
  r.bare_render_fps = 1000.0 / BareRenderMs("st12_green_box", o.width, o.height);
  const fs::path dir = fs::temp_directory_path() / ("seeksim_bench_generate_" + std::to_string(getpid()));
  fs::remove_all(dir);
  std::ostringstream quiet;
  for (int workers : {1, 2}) {
    GenerateOptions g;
    g.scenario = o.scenario;
    g.frames = o.frames;
    g.width = o.width;
    g.height = o.height;
    g.workers = workers;
    g.quiet = true;
    g.out = (dir / std::to_string(workers)).string();
    const GenerateReport report = GenerateDataset(g, quiet);
    (workers == 1 ? r.fps_1_worker : r.fps_2_workers) = report.fps;
  }
  fs::remove_all(dir);
  r.speedup_2_workers = r.fps_1_worker > 0 ? r.fps_2_workers / r.fps_1_worker : 0;
  r.ratio_1_worker_to_bare = r.bare_render_fps > 0 ? r.fps_1_worker / r.bare_render_fps : 0;
  return r;
}

std::string FormatGenerateBenchmark(const GenerateBenchmarkResult& r) {
  char s[512];
  std::snprintf(s, sizeof s,
                "dataset generation, %d frames at %dx%d (RGB, depth, labels, masks, BOP JSON):\n"
                "  %-34s %8.1f fps\n  %-34s %8.1f fps   (%.2f x bare)\n  %-34s %8.1f fps   (%.2f x one worker)\n",
                r.frames, r.width, r.height, "bare render (RGB + depth)", r.bare_render_fps, "generate, 1 worker",
                r.fps_1_worker, r.ratio_1_worker_to_bare, "generate, 2 workers", r.fps_2_workers, r.speedup_2_workers);
  return s;
}

nlohmann::json GenerateBenchmarkJson(const GenerateBenchmarkResult& r) {
  return {{"schema_version", 1}, {"git_revision", kGitRevision}, {"frames", r.frames}, {"width", r.width},
          {"height", r.height}, {"bare_render_fps", r.bare_render_fps}, {"fps_1_worker", r.fps_1_worker},
          {"fps_2_workers", r.fps_2_workers}, {"speedup_2_workers", r.speedup_2_workers},
          {"ratio", r.ratio_1_worker_to_bare}};
}

SweepPointBenchmarkResult RunSweepPointBenchmark(const SweepPointBenchmarkOptions& o) {
  GreenBoxTrialOptions t = LoadGreenBoxScenario(o.scenario);
  t.trials = o.trials;
  if (!o.model_dir.empty()) t.model_dir = o.model_dir;
  SweepPointBenchmarkResult r;
  r.trials = o.trials;
  r.bare_render_ms = BareRenderMs("st12_green_box", t.view.width, t.view.height);
  std::ostringstream quiet;
  // The first run after a build trains its detector (minutes): that is not the sweep point's time.
  const auto trained = std::chrono::steady_clock::now();
  t.model_dir = GreenBoxModelDir(t, quiet);
  r.training_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - trained).count();
  const auto t0 = std::chrono::steady_clock::now();
  const GreenBoxSummary s = RunGreenBoxTrials(t, quiet);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const GreenBoxTrial& trial : s.runs) r.snapshots += trial.result.snapshots;
  r.ratio_to_bare = r.snapshots > 0 ? r.wall_s / (r.snapshots * r.bare_render_ms / 1000) : 0;
  r.goal_met = r.wall_s < r.goal_s;
  return r;
}

std::string FormatSweepPointBenchmark(const SweepPointBenchmarkResult& r) {
  char s[512];
  std::snprintf(s, sizeof s,
                "one sweep point: %d green-box trials, %d snapshots\n  %-36s %8.1f s   (goal < %.0f s: %s)\n"
                "  %-36s %8.1f s\n  %-36s %8.2f\n  %-36s %8.1f s   (not in the wall time)\n",
                r.trials, r.snapshots, "wall time", r.wall_s, r.goal_s, r.goal_met ? "met" : "NOT met",
                "bare render of as many snapshots", r.snapshots * r.bare_render_ms / 1000, "ratio (wall / bare)",
                r.ratio_to_bare, "detector training or cache load", r.training_s);
  return s;
}

nlohmann::json SweepPointBenchmarkJson(const SweepPointBenchmarkResult& r) {
  return {{"schema_version", 1}, {"git_revision", kGitRevision}, {"trials", r.trials}, {"snapshots", r.snapshots},
          {"wall_s", r.wall_s}, {"bare_render_ms", r.bare_render_ms}, {"ratio", r.ratio_to_bare},
          {"goal_s", r.goal_s}, {"goal_met", r.goal_met}, {"training_s", r.training_s}};
}

}  // namespace seeksim::scenarios
