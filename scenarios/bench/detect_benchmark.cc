#include "scenarios/bench/detect_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

#include "detector/graph/target_detector.h"
#include "scenarios/experiments/build_info.h"
#include "scenarios/experiments/statistics.h"
#include "scenarios/setup/target_dataset.h"
#include "sim/check.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios {

DetectBenchmarkResult RunDetectBenchmark(const DetectBenchmarkOptions& o) {
  SEEKSIM_THROW_UNLESS(o.frames >= 1, "--frames = " << o.frames << " must be >= 1");
  namespace graph = detector::graph;
  using Clock = std::chrono::steady_clock;
  // A new placement of the target and a new view of it for every frame, as the detection
  // scenarios and Table III draw them (target_dataset.h), each through the Xtion model.
  TargetScene scene(o.target);
  const sim::SensorNoiseOptions noise = sim::SensorNoiseOptions::Xtion();
  const graph::TargetDetector detector = graph::TargetDetector::Load(o.target, o.order_file);
  SEEKSIM_THROW_UNLESS(o.method == "pcl" || o.method == "opencv" || o.method == "cells",
                       "--method '" << o.method << "' must be pcl, opencv or cells");
  graph::SegmentationOptions segmentation;
  segmentation.method = o.method == "pcl"      ? graph::SegmentationMethod::kPcl
                        : o.method == "cells" ? graph::SegmentationMethod::kCells
                                              : graph::SegmentationMethod::kOpenCv;
  std::mt19937_64 rng(o.seed);
  std::vector<double> segment, build, check, total;
  DetectBenchmarkResult r;
  for (int i = -1; i < o.frames; ++i) {
    std::optional<sim::RgbdFrame> view = scene.PlaceAndView(true, rng, o.width, o.height, 1.0, noise.min_range, 50);
    SEEKSIM_THROW_UNLESS(view, "bench detect: no reachable view of the " << o.target << " in 50 draws");
    sim::RgbdFrame& frame = *view;
    sim::ApplySensorNoise(noise, rng, frame);
    // Bare segmentation, then the whole detection, on the same frame.
    const double seg = graph::SegmentOnGrid(frame, segmentation).ms;
    const auto t0 = Clock::now();
    const graph::SceneGraph g = graph::SceneGraph::Build(frame, segmentation);
    const graph::GraphDetections found = detector.Detect(g);
    const double all = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (i < 0) continue;  // warm-up
    segment.push_back(seg);
    build.push_back(g.build_ms);
    check.push_back(1000 * found.match.stats.total_seconds);
    total.push_back(all);
    r.detections += found.count() > 0;
  }
  r.frames = o.frames;
  r.segment_ms = Median(segment);
  r.graph_ms = Median(build);
  r.check_ms = Median(check);
  r.detect_ms = Median(total);
  return r;
}

std::string FormatDetectBenchmark(const DetectBenchmarkResult& r, const DetectBenchmarkOptions& o) {
  char line[512];
  std::snprintf(line, sizeof line,
                "%s detection (%s segmentation) at %dx%d, median of %d views (a new placement and view each, xtion noise), found in %d\n"
                "  bare segmentation   %8.1f ms\n  scene graph         %8.1f ms\n  constraint checking %8.2f ms\n"
                "  whole detection     %8.1f ms   (%.2fx the bare segmentation; goal <= 30 ms)\n",
                o.target.c_str(), o.method.c_str(), o.width, o.height, r.frames, r.detections, r.segment_ms, r.graph_ms, r.check_ms, r.detect_ms,
                r.detect_ms / std::max(r.segment_ms, 1e-9));
  return line;
}

nlohmann::json DetectBenchmarkJson(const DetectBenchmarkResult& r, const DetectBenchmarkOptions& o) {
  return {{"schema_version", 1}, {"git_revision", kGitRevision}, {"seed", o.seed}, {"width", o.width},
          {"height", o.height}, {"target", o.target}, {"method", o.method}, {"frames", r.frames}, {"segment_ms", r.segment_ms}, {"graph_ms", r.graph_ms},
          {"check_ms", r.check_ms}, {"detect_ms", r.detect_ms}, {"ratio", r.detect_ms / std::max(r.segment_ms, 1e-9)},
          {"detections", r.detections}};
}

}  // namespace seeksim::scenarios
