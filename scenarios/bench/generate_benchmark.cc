#include "scenarios/bench/generate_benchmark.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "scenarios/experiments/build_info.h"
#include "scenarios/datasets/dataset_generation.h"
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
  const double bare_before_ms = BareRenderMs("st12_green_box", o.width, o.height);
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
  const double bare_after_ms = BareRenderMs("st12_green_box", o.width, o.height);
  r.bare_render_fps_before = 1000.0 / bare_before_ms;
  r.bare_render_fps_after = 1000.0 / bare_after_ms;
  r.bare_render_fps = 1000.0 / (0.5 * (bare_before_ms + bare_after_ms));
  r.speedup_2_workers = r.fps_1_worker > 0 ? r.fps_2_workers / r.fps_1_worker : 0;
  r.ratio_1_worker_to_bare = r.bare_render_fps > 0 ? r.fps_1_worker / r.bare_render_fps : 0;
  return r;
}

std::string FormatGenerateBenchmark(const GenerateBenchmarkResult& r) {
  char s[768];
  std::snprintf(s, sizeof s,
                "dataset generation, %d frames at %dx%d (RGB, depth, labels, masks, BOP JSON):\n"
                "  %-34s %8.1f fps   (%.1f before the runs, %.1f after)\n  %-34s %8.1f fps   (%.2f x bare)\n  %-34s %8.1f fps   (%.2f x one worker)\n",
                r.frames, r.width, r.height, "bare render (RGB + depth)", r.bare_render_fps, r.bare_render_fps_before, r.bare_render_fps_after,
                "generate, 1 worker",
                r.fps_1_worker, r.ratio_1_worker_to_bare, "generate, 2 workers", r.fps_2_workers, r.speedup_2_workers);
  return s;
}

nlohmann::json GenerateBenchmarkJson(const GenerateBenchmarkResult& r) {
  return {{"schema_version", 2}, {"git_revision", kGitRevision}, {"frames", r.frames}, {"width", r.width},
          {"height", r.height}, {"bare_render_fps", r.bare_render_fps},
          {"bare_render_fps_before", r.bare_render_fps_before}, {"bare_render_fps_after", r.bare_render_fps_after}, {"fps_1_worker", r.fps_1_worker},
          {"fps_2_workers", r.fps_2_workers}, {"speedup_2_workers", r.speedup_2_workers},
          {"ratio", r.ratio_1_worker_to_bare}};
}

}  // namespace seeksim::scenarios
