#include "scenarios/bench/interact_benchmark.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "scenarios/bench/render_benchmark.h"
#include "scenarios/experiments/build_info.h"

namespace seeksim::scenarios {
namespace fs = std::filesystem;

InteractBenchmarkResult RunInteractBenchmark(const InteractBenchmarkOptions& o) {
  InteractionRunOptions run;
  run.width = o.width;
  run.height = o.height;
  run.pipelined = o.pipelined;
  // What `seeksim interact --out` writes, into a folder of its own.
  const fs::path dir = fs::temp_directory_path() / ("seeksim_bench_interact_" + std::to_string(getpid()));
  fs::remove_all(dir);
  run.out = dir.string();
  std::ostringstream quiet;
  InteractBenchmarkResult r;
  const InteractionScenario scenario = InteractionScenario::Load(o.scenario);
  r.bare_render_fps = 1000.0 / BareRenderMs(scenario.scene, o.width, o.height);
  try {
    r.session = RunInteraction(scenario, run, quiet);
  } catch (...) {
    fs::remove_all(dir);
    throw;
  }
  fs::remove_all(dir);
  r.ratio = r.session.loop_fps / std::max(r.bare_render_fps, 1e-9);
  r.goal_met = r.session.loop_fps >= o.goal_fps;
  return r;
}

std::string FormatInteractBenchmark(const InteractBenchmarkResult& r, const InteractBenchmarkOptions& o) {
  const InteractionResult& s = r.session;
  std::ostringstream os;
  char line[200];
  os << "interaction " << s.scenario << ", " << s.frames.size() << " frames at " << s.width << "x" << s.height
     << " (medians per frame, wall clock)\n";
  std::snprintf(line, sizeof line, "%-36s %9s %9s\n", "stage", "ms", "fps");
  os << line;
  std::snprintf(line, sizeof line, "%-36s %9.2f %9.1f   (the scene alone, before the session)\n", "bare render (baseline)",
                1000 / std::max(r.bare_render_fps, 1e-9), r.bare_render_fps);
  os << line;
  std::snprintf(line, sizeof line, "%-36s %9.2f %9.1f   (mean: physics to MP4)\n", "whole loop", 1000 / std::max(s.loop_fps, 1e-9),
                s.loop_fps);
  os << line;
  std::snprintf(line, sizeof line, "%-36s %9.2f %9.1f\n", "render in the loop", s.render_ms, s.render_fps);
  os << line;
  std::snprintf(line, sizeof line, "%-36s %9.2f %9.1f\n", "detection (pointing-hand tracker)", s.detect_ms, 1000 / std::max(s.detect_ms, 1e-9));
  os << line;
  std::snprintf(line, sizeof line, "%-36s %9.3f\n", "interaction (state machine)", s.interact_ms);
  os << line;
  std::snprintf(line, sizeof line, "%-36s %9.2f %9.1f\n", "detection + interaction", s.detect_ms + s.interact_ms, s.fps);
  os << line;
  std::snprintf(line, sizeof line, "whole loop / bare render rate: %.2f\n", r.ratio);
  os << line;
  std::snprintf(line, sizeof line, "goal: whole loop >= %.0f fps: %s (hand found in %d of %zu frames; command %s)\n", o.goal_fps,
                r.goal_met ? "met" : "NOT met", s.detected_frames, s.frames.size(), s.command ? s.command->c_str() : "none");
  os << line << FormatDirectionErrors(s);
  return os.str();
}

nlohmann::json InteractBenchmarkJson(const InteractBenchmarkResult& r, const InteractBenchmarkOptions& o) {
  const InteractionResult& s = r.session;
  nlohmann::json j = {{"schema_version", 1}, {"scenario", s.scenario}, {"seed", s.seed}, {"git_revision", kGitRevision},
          {"width", s.width}, {"height", s.height}, {"frames", s.frames.size()}, {"loop_fps", s.loop_fps}, {"fps", s.fps},
          {"bare_render_fps", r.bare_render_fps}, {"render_fps", s.render_fps}, {"detect_ms", s.detect_ms}, {"interact_ms", s.interact_ms},
          {"render_ms", s.render_ms}, {"ratio", r.ratio}, {"goal_fps", o.goal_fps}, {"goal_met", r.goal_met}, {"pipelined", o.pipelined}};
  j.update(DirectionErrorsJson(s));
  return j;
}

}  // namespace seeksim::scenarios
