#include "scenarios/bench/render_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <sstream>

#include "scenarios/experiments/build_info.h"
#include "scenarios/experiments/statistics.h"
#include "scenarios/experiments/scene_catalog.h"
#include "sim/check.h"
#include "sim/point_cloud.h"
#include "sim/renderer.h"
#include "sim/sensor_noise.h"
#include "sim/world.h"

namespace seeksim::scenarios {
namespace {

using Clock = std::chrono::steady_clock;


double MillisecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

RenderBenchmarkResult RunRenderBenchmark(const RenderBenchmarkOptions& o) {
  SEEKSIM_THROW_UNLESS(o.frames > 0, "--frames = " << o.frames << " must be positive");
  SEEKSIM_THROW_UNLESS(o.physics_seconds > 0, "physics seconds " << o.physics_seconds << " must be positive");
  std::vector<SceneInfo> scenes;
  if (o.scenes.empty()) {
    scenes = ShippedScenes();
  } else {
    for (const std::string& s : o.scenes) scenes.push_back(ResolveScene(s));
  }
  RenderBenchmarkResult result;
  result.width = o.width;
  result.height = o.height;
  result.frames = o.frames;
  std::vector<unsigned char> rgb(3 * static_cast<size_t>(o.width) * o.height);
  std::vector<float> depth(static_cast<size_t>(o.width) * o.height);
  for (const SceneInfo& scene : scenes) {
    SEEKSIM_THROW_UNLESS(!scene.robot_camera.empty(), "bench: scene '" << scene.path << "' has no robot camera");
    sim::World world = LoadScene(scene);
    sim::Renderer renderer(world);
    result.gl = renderer.gl_renderer();
    const int camera = world.camera_id(scene.robot_camera);
    sim::RenderOptions options;
    options.width = o.width;
    options.height = o.height;
    std::vector<double> bare, full, noisy;
    // Both paths keep their buffers across frames, as a streaming loop does.
    sim::RgbdFrame frame;
    sim::PointCloud cloud;
    const std::string preset = o.noise.empty() ? scene.default_noise : o.noise;
    const sim::SensorNoiseOptions noise = sim::SensorNoiseOptions::FromName(preset);
    std::mt19937_64 rng(1);
    // Interleaved, so that both methods see the same machine load.
    for (int i = -3; i < o.frames; ++i) {
      auto t0 = Clock::now();
      renderer.RenderRaw(world, camera, o.width, o.height, rgb.data(), depth.data());
      const double b = MillisecondsSince(t0);
      t0 = Clock::now();
      renderer.Render(world, camera, options, frame,
                      [&cloud](const sim::RgbdFrame& f) { sim::CloudInBase(f, cloud); });
      const double f = MillisecondsSince(t0);
      t0 = Clock::now();
      sim::ApplySensorNoise(noise, rng, frame);
      const double n = MillisecondsSince(t0);
      if (i >= 0) {
        bare.push_back(b);
        full.push_back(f);
        noisy.push_back(n);
      }
    }
    SceneRenderTiming t;
    t.scene = scene.name.empty() ? scene.path : scene.name;
    t.camera = scene.robot_camera;
    t.bare_ms = Median(bare);
    t.full_ms = Median(full);
    t.ratio = t.full_ms / t.bare_ms;
    t.noise = preset;
    t.noise_ms = Median(noisy);
    t.preset_ratio = (t.bare_ms + t.noise_ms) / t.bare_ms;
    result.worst_preset_ratio = std::max(result.worst_preset_ratio, t.preset_ratio);
    const int steps = static_cast<int>(o.physics_seconds / world.timestep());
    const auto t0 = Clock::now();
    world.Step(steps);
    t.realtime_factor = steps * world.timestep() / (MillisecondsSince(t0) / 1000.0);
    result.worst_ratio = std::max(result.worst_ratio, t.ratio);
    result.scenes.push_back(t);
  }
  return result;
}

double BareRenderMs(const std::string& scene, int width, int height) {
  RenderBenchmarkOptions r;
  r.scenes = {scene};
  r.width = width;
  r.height = height;
  r.frames = 30;
  r.physics_seconds = 0.1;
  return RunRenderBenchmark(r).scenes.at(0).bare_ms;
}

std::string FormatTable(const RenderBenchmarkResult& r) {
  std::ostringstream os;
  char line[256];
  os << "render benchmark at " << r.width << "x" << r.height << ", median of " << r.frames
     << " frames, GL " << r.gl << "\n";
  std::snprintf(line, sizeof line, "%-18s %-20s %10s %10s %8s %12s %16s %16s\n", "scene", "camera", "bare ms",
                "full ms", "ratio", "physics RTF", "sensor model ms", "(bare+model)/bare");
  os << line;
  for (const SceneRenderTiming& t : r.scenes) {
    std::snprintf(line, sizeof line, "%-18s %-20s %10.2f %10.2f %8.3f %12.1f %16.2f %16.3f  (%s)\n", t.scene.c_str(),
                  t.camera.c_str(), t.bare_ms, t.full_ms, t.ratio, t.realtime_factor, t.noise_ms, t.preset_ratio, t.noise.c_str());
    os << line;
  }
  std::snprintf(line, sizeof line, "worst full/bare ratio: %.3f (goal <= 1.3); worst (bare + sensor model)/bare: %.3f (goal <= 1.3)\n",
                r.worst_ratio, r.worst_preset_ratio);
  os << line;
  return os.str();
}

nlohmann::json ToJson(const RenderBenchmarkResult& r) {
  nlohmann::json j;
  j["schema_version"] = 1;
  j["git_revision"] = kGitRevision;
  j["seed"] = 1;  // the sensor model's generator
  j["width"] = r.width;
  j["height"] = r.height;
  j["frames"] = r.frames;
  j["gl"] = r.gl;
  j["ratio"] = r.worst_ratio;
  j["preset_ratio"] = r.worst_preset_ratio;
  j["scenes"] = nlohmann::json::array();
  for (const SceneRenderTiming& t : r.scenes) {
    j["scenes"].push_back({{"scene", t.scene},
                           {"camera", t.camera},
                           {"bare_ms", t.bare_ms},
                           {"full_ms", t.full_ms},
                           {"ratio", t.ratio},
                           {"physics_realtime_factor", t.realtime_factor},
                           {"noise", t.noise},
                           {"noise_ms", t.noise_ms},
                           {"preset_ratio", t.preset_ratio}});
  }
  return j;
}

}  // namespace seeksim::scenarios
