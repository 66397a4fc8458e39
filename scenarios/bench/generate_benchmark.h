#pragma once
// `seeksim bench generate`: dataset generation (640x480 RGB, depth, labels,
// masks, BOP JSON) with one worker process and with two, beside the bare render
// rate of the same scene measured in the same run.
// `seeksim bench sweep-point`: one 100-trial green-box sweep point (the unit of
// `seeksim tune`), its wall time against the one-minute goal, and against the
// bare render cost of as many snapshots, measured in the same run.

#include <nlohmann/json.hpp>
#include <string>

namespace seeksim::scenarios {

struct GenerateBenchmarkOptions {
  std::string scenario = "st12_green_box";
  int frames = 120;
  int width = 640, height = 480;
};

struct GenerateBenchmarkResult {
  int frames = 0, width = 0, height = 0;
  double bare_render_fps = 0;   // mjr_render + readPixels of RGB and depth, no labels or files
  double fps_1_worker = 0, fps_2_workers = 0;
  double speedup_2_workers = 0;  // fps_2_workers / fps_1_worker
  double ratio_1_worker_to_bare = 0;
};

GenerateBenchmarkResult RunGenerateBenchmark(const GenerateBenchmarkOptions& options);
std::string FormatGenerateBenchmark(const GenerateBenchmarkResult& result);
nlohmann::json GenerateBenchmarkJson(const GenerateBenchmarkResult& result);

struct SweepPointBenchmarkOptions {
  std::string scenario = "st12_green_box";
  int trials = 100;
  std::string model_dir;  // empty = the scenario's
};

struct SweepPointBenchmarkResult {
  int trials = 0, snapshots = 0;
  double wall_s = 0;
  double bare_render_ms = 0;       // per frame at the scenario's size
  double ratio_to_bare = 0;        // wall / (snapshots x bare render)
  double training_s = 0;           // resolving the detector before the clock starts (training it on a build's first run)
  double goal_s = 60;
  bool goal_met = false;
};

SweepPointBenchmarkResult RunSweepPointBenchmark(const SweepPointBenchmarkOptions& options);
std::string FormatSweepPointBenchmark(const SweepPointBenchmarkResult& result);
nlohmann::json SweepPointBenchmarkJson(const SweepPointBenchmarkResult& result);

}  // namespace seeksim::scenarios
