#pragma once
// `seeksim bench generate`: dataset generation (640x480 RGB, depth, labels,
// masks, BOP JSON) with one worker process and with two, beside the bare render
// rate of the same scene measured in the same run.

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
  // mjr_render + readPixels of RGB and depth, no labels or files: measured before the runs and after
  // them; the baseline is the rate of their mean frame time.
  double bare_render_fps_before = 0, bare_render_fps_after = 0, bare_render_fps = 0;
  double fps_1_worker = 0, fps_2_workers = 0;
  double speedup_2_workers = 0;  // fps_2_workers / fps_1_worker
  double ratio_1_worker_to_bare = 0;
};

GenerateBenchmarkResult RunGenerateBenchmark(const GenerateBenchmarkOptions& options);
std::string FormatGenerateBenchmark(const GenerateBenchmarkResult& result);
nlohmann::json GenerateBenchmarkJson(const GenerateBenchmarkResult& result);

}  // namespace seeksim::scenarios
