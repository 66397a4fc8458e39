#pragma once
// `seeksim bench render`: per shipped scene at one resolution, the bare MuJoCo
// cost (mjr_render + mjr_readPixels of RGB and raw depth) against the full
// RgbdFrame (RGB, metric depth, labels, base-frame cloud), measured
// interleaved in one run, plus the physics real-time factor and the time of
// the scene's sensor model on the full frame (its own figure, not in "full"), and the bare render
// with it against the bare render (the colour camera's cost goal: <= 1.3 with every effect on).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace seeksim::scenarios {

struct RenderBenchmarkOptions {
  int width = 640;
  int height = 480;
  int frames = 30;          // timed frames per method and scene (after 3 warm-up frames)
  double physics_seconds = 2.0;  // simulated seconds stepped for the real-time factor
  std::vector<std::string> scenes;  // empty = every shipped scene
  std::string noise;                // the sensor preset (or preset file) to time; empty = each scene's own
};

struct SceneRenderTiming {
  std::string scene, camera;
  double bare_ms = 0;       // median ms/frame
  double full_ms = 0;       // median ms/frame
  double ratio = 0;         // full / bare
  double realtime_factor = 0;  // simulated seconds per wall second
  std::string noise;        // the scene's sensor preset
  double noise_ms = 0;      // median ms/frame of that preset on the full frame (sim::ApplySensorNoise)
  double preset_ratio = 0;  // (bare + noise) / bare: a frame through the sensor model against the bare render
};

struct RenderBenchmarkResult {
  std::vector<SceneRenderTiming> scenes;
  double worst_ratio = 0;
  double worst_preset_ratio = 0;
  std::string gl;
  int width = 0, height = 0, frames = 0;
};

RenderBenchmarkResult RunRenderBenchmark(const RenderBenchmarkOptions& options);
// The median bare render of a scene's robot camera at width x height (30 frames): the baseline the
// other benchmarks measure in their own run.
double BareRenderMs(const std::string& scene, int width, int height);
std::string FormatTable(const RenderBenchmarkResult& result);
// Same figures; the headline full/bare at the worst scene under "ratio".
nlohmann::json ToJson(const RenderBenchmarkResult& result);

}  // namespace seeksim::scenarios
