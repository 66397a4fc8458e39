#pragma once
// `seeksim bench detect`: the whole seed 000 detection (segmentation, scene
// graph, constraint checking, description) of a target (handle drawer or
// pointing hand) on the Baxter's wrist camera frame of its scene at the
// given resolution, beside the bare plane segmentation (depth smoothing,
// normals and OrganizedMultiPlaneSegmentation) measured in the same run.

#include <nlohmann/json.hpp>
#include <string>

namespace seeksim::scenarios {

struct DetectBenchmarkOptions {
  int width = 640, height = 480;
  int frames = 10;
  std::uint64_t seed = 1;
  std::string target = "handle_drawer";  // handle_drawer | pointing_hand
  std::string method = "pcl";  // pcl | opencv
  std::string order_file;      // a learned order (seeksim table3 --orders-out); empty = file order
};

struct DetectBenchmarkResult {
  double segment_ms = 0;   // median
  double graph_ms = 0;     // median, scene graph after segmentation
  double check_ms = 0;     // median, Algorithm 1 lines 2-15
  double detect_ms = 0;    // median, everything
  int detections = 0;      // frames with the target found
  int frames = 0;
};

DetectBenchmarkResult RunDetectBenchmark(const DetectBenchmarkOptions& options);
std::string FormatDetectBenchmark(const DetectBenchmarkResult& r, const DetectBenchmarkOptions& o);
nlohmann::json DetectBenchmarkJson(const DetectBenchmarkResult& r, const DetectBenchmarkOptions& o);

}  // namespace seeksim::scenarios
