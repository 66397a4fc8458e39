#include "scenarios/bench/segment_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

#include "detector/graph/plane_segmentation.h"
#include "detector/graph/scene_graph.h"
#include "scenarios/datasets/frame_file.h"
#include "scenarios/experiments/build_info.h"
#include "scenarios/experiments/statistics.h"
#include "scenarios/setup/target_dataset.h"
#include "scenarios/trials/segmentation_scoring.h"
#include "sim/check.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios {
namespace {

namespace fs = std::filesystem;
namespace graph = detector::graph;

struct Segmented {
  graph::PlaneSegments planes;  // on the segmented grid
  double ms = 0;                // median of the repeats
  int downsample = 1;
};

Segmented Segment(const sim::SensorFrame& frame, graph::SegmentationOptions o, graph::SegmentationMethod method, int repeats) {
  o.method = method;
  Segmented s;
  std::vector<double> ms;
  for (int i = 0; i < repeats; ++i) {
    const graph::GridSegmentation grid = graph::SegmentOnGrid(frame, o);
    s.planes = grid.planes;
    s.downsample = grid.options.downsample;
    ms.push_back(grid.ms);
  }
  s.ms = Median(ms);
  return s;
}

// The median over the reference's planes of the IoU with the candidate's plane that overlaps it most.
double PlaneIouMedian(const cv::Mat& reference, int reference_count, const cv::Mat& candidate, int candidate_count) {
  if (reference_count == 0) return candidate_count == 0 ? 1.0 : 0.0;
  std::vector<std::map<int, int>> overlap(reference_count);
  std::vector<int> ref_px(reference_count, 0), cand_px(candidate_count, 0);
  for (int r = 0; r < reference.rows; ++r) {
    for (int c = 0; c < reference.cols; ++c) {
      const int a = reference.at<int>(r, c), b = candidate.at<int>(r, c);
      if (a >= 0) ++ref_px[a];
      if (b >= 0) ++cand_px[b];
      if (a >= 0 && b >= 0) ++overlap[a][b];
    }
  }
  std::vector<double> ious;
  for (int a = 0; a < reference_count; ++a) {
    if (ref_px[a] == 0) continue;
    double best = 0;
    for (const auto& [b, n] : overlap[a]) best = std::max(best, static_cast<double>(n) / (ref_px[a] + cand_px[b] - n));
    ious.push_back(best);
  }
  return ious.empty() ? 0.0 : Median(ious);
}

SegmentFrameResult Compare(const std::string& name, const sim::SensorFrame& frame, const cv::Mat& labels,
                           const graph::SegmentationOptions& options, int repeats) {
  const Segmented cells = Segment(frame, options, graph::SegmentationMethod::kCells, repeats);
  const Segmented pcl = Segment(frame, options, graph::SegmentationMethod::kPcl, repeats);
  SegmentFrameResult r;
  r.frame = name;
  r.cells_ms = cells.ms;
  r.pcl_ms = pcl.ms;
  r.cells_planes = cells.planes.count;
  r.pcl_planes = pcl.planes.count;
  r.plane_iou_median = PlaneIouMedian(pcl.planes.labels, pcl.planes.count, cells.planes.labels, cells.planes.count);
  const cv::Size size = frame.depth.size();
  const SegmentationScore a = ScoreSegmentation(graph::UpsampleLabels(cells.planes.labels, size, cells.downsample), frame.depth, labels);
  const SegmentationScore b = ScoreSegmentation(graph::UpsampleLabels(pcl.planes.labels, size, pcl.downsample), frame.depth, labels);
  r.cells_coverage = a.coverage;
  r.pcl_coverage = b.coverage;
  r.cells_table_iou = a.table_iou;
  r.pcl_table_iou = b.table_iou;
  return r;
}

// The real frames the benchmark reads, with the options their SOURCE.md gives (TUM: K and depth /
// 5000); only those present.
std::vector<FrameFileOptions> RealFrames(const fs::path& dir) {
  std::vector<FrameFileOptions> frames;
  auto add = [&](const fs::path& path, std::optional<std::array<double, 4>> K = std::nullopt, double scale = 0) {
    if (!fs::exists(path)) return;
    FrameFileOptions o;
    o.path = path.string();
    o.K = K;
    o.depth_scale = scale;
    frames.push_back(o);
  };
  for (const char* f : {"mosd_boxes_table/test0.pcd", "mosd_boxes_table/test16.pcd", "mosd_boxes_table/test60.pcd",
                        "pcl_kinect_grabber/frame_20121214T142255.814212.pcd", "pcl_office1/office1.pcd",
                        "pcl_table_mug_stereo/table_scene_mug_stereo_textured.pcd"}) {
    add(dir / f);
  }
  for (const char* f : {"frame_20121214T142256.068683_rgb.png", "frame_20121214T142256.332395_rgb.png"}) add(dir / "pcl_kinect_grabber" / f);
  if (fs::is_directory(dir / "tum_fr1_xyz" / "rgb")) {
    std::vector<fs::path> tum;
    for (const auto& e : fs::directory_iterator(dir / "tum_fr1_xyz" / "rgb")) {
      if (e.path().extension() == ".png") tum.push_back(e.path());
    }
    std::sort(tum.begin(), tum.end());
    for (const fs::path& p : tum) add(p, std::array<double, 4>{525, 525, 319.5, 239.5}, 5000);
  }
  return frames;
}

std::string DefaultRealDir() {
  return (fs::path(SEEKSIM_MODELS_DIR) / ".." / ".." / "shared" / "real").lexically_normal().string();
}

}  // namespace

void SegmentBenchmarkOptions::Validate() const {
  SEEKSIM_THROW_UNLESS(frames >= 0 && frames <= 1000, "--frames = " << frames << " must be in [0, 1000]");
  SEEKSIM_THROW_UNLESS(repeats >= 1 && repeats <= 100, "--repeats = " << repeats << " must be in [1, 100]");
  SEEKSIM_THROW_UNLESS(real_dir.empty() || fs::is_directory(real_dir), "--real " << real_dir << ": no such folder");
}

SegmentBenchmarkResult RunSegmentBenchmark(const SegmentBenchmarkOptions& o) {
  o.Validate();
  SegmentBenchmarkResult result;
  const sim::SensorNoiseOptions noise = sim::SensorNoiseOptions::Xtion();
  std::mt19937_64 rng(o.seed);
  for (const char* target : {"handle_drawer", "pointing_hand"}) {
    if (o.frames == 0) break;
    TargetScene scene(target);
    for (int i = 0; i < o.frames; ++i) {
      std::optional<sim::RgbdFrame> view = scene.PlaceAndView(true, rng, 640, 480, 1.0, noise.min_range, 50);
      SEEKSIM_THROW_UNLESS(view, "bench segment: no reachable view of the " << target << " in 50 draws");
      sim::ApplySensorNoise(noise, rng, *view);
      result.frames.push_back(Compare(std::string(target) + " view " + std::to_string(i), *view, cv::Mat(), {}, o.repeats));
    }
  }
  const std::string dir = o.real_dir.empty() ? DefaultRealDir() : o.real_dir;
  if (fs::is_directory(dir)) {
    result.real_dir = dir;
    for (const FrameFileOptions& f : RealFrames(dir)) {
      const CapturedFrame captured = ReadFrameFile(f);
      const std::string name = fs::relative(f.path, dir).string();
      result.frames.push_back(Compare(name, captured.frame, captured.labels, CapturedFrameSegmentation(), o.repeats));
    }
  }
  SEEKSIM_THROW_UNLESS(!result.frames.empty(), "bench segment: no frame (--frames 0 and no real frames in " << dir << ")");
  std::vector<double> cells, pcl, iou, coverage_real, coverage_all;
  for (const SegmentFrameResult& f : result.frames) {
    cells.push_back(f.cells_ms);
    pcl.push_back(f.pcl_ms);
    iou.push_back(f.plane_iou_median);
    coverage_all.push_back(f.cells_coverage);
    if (f.frame.find(" view ") == std::string::npos) coverage_real.push_back(f.cells_coverage);
    if (f.cells_table_iou) result.table_iou_min = std::min(result.table_iou_min.value_or(1.0), *f.cells_table_iou);
  }
  result.cells_ms_median = Median(cells);
  result.pcl_ms_median = Median(pcl);
  result.ratio = result.cells_ms_median / std::max(result.pcl_ms_median, 1e-9);
  result.plane_iou_median = Median(iou);
  const std::vector<double>& coverage = coverage_real.empty() ? coverage_all : coverage_real;
  result.coverage_min = *std::min_element(coverage.begin(), coverage.end());
  return result;
}

std::string FormatSegmentBenchmark(const SegmentBenchmarkResult& r) {
  std::ostringstream os;
  char line[512];
  os << "plane segmentation, cells (CAPE-class) beside PCL's OrganizedMultiPlaneSegmentation, the same frames, median of the repeats\n";
  std::snprintf(line, sizeof line, "  %-52s %9s %9s %7s %7s %9s %9s %8s %8s\n", "frame", "cells ms", "pcl ms", "cells", "pcl",
                "cells cov", "pcl cov", "IoU med", "table");
  os << line;
  for (const SegmentFrameResult& f : r.frames) {
    std::string table = "-";
    if (f.cells_table_iou && f.pcl_table_iou) {
      char t[32];
      std::snprintf(t, sizeof t, "%.3f/%.3f", *f.cells_table_iou, *f.pcl_table_iou);
      table = t;
    }
    std::snprintf(line, sizeof line, "  %-52s %9.2f %9.2f %7d %7d %9.3f %9.3f %8.3f %8s\n", f.frame.substr(0, 52).c_str(), f.cells_ms,
                  f.pcl_ms, f.cells_planes, f.pcl_planes, f.cells_coverage, f.pcl_coverage, f.plane_iou_median, table.c_str());
    os << line;
  }
  if (r.real_dir.empty()) os << "  (../shared/real/ is absent: simulated frames only)\n";
  std::snprintf(line, sizeof line,
                "median ms: cells %.2f, pcl %.2f, cells / pcl %.3f; plane IoU median %.3f; cells coverage min %.3f; cells table IoU min %s\n",
                r.cells_ms_median, r.pcl_ms_median, r.ratio, r.plane_iou_median, r.coverage_min,
                r.table_iou_min ? std::to_string(*r.table_iou_min).substr(0, 5).c_str() : "-");
  os << line;
  return os.str();
}

nlohmann::json SegmentBenchmarkJson(const SegmentBenchmarkResult& r, const SegmentBenchmarkOptions& o) {
  nlohmann::json frames = nlohmann::json::array();
  for (const SegmentFrameResult& f : r.frames) {
    nlohmann::json j = {{"frame", f.frame},           {"cells_ms", f.cells_ms},           {"pcl_ms", f.pcl_ms},
                        {"cells_planes", f.cells_planes}, {"pcl_planes", f.pcl_planes},     {"cells_coverage", f.cells_coverage},
                        {"pcl_coverage", f.pcl_coverage}, {"plane_iou_median", f.plane_iou_median}};
    if (f.cells_table_iou) j["cells_table_iou"] = *f.cells_table_iou;
    if (f.pcl_table_iou) j["pcl_table_iou"] = *f.pcl_table_iou;
    frames.push_back(j);
  }
  nlohmann::json j = {{"schema_version", 1},          {"git_revision", kGitRevision},     {"seed", o.seed},
                      {"repeats", o.repeats},         {"real_dir", r.real_dir},           {"cells_ms_median", r.cells_ms_median},
                      {"pcl_ms_median", r.pcl_ms_median}, {"ratio", r.ratio},             {"plane_iou_median", r.plane_iou_median},
                      {"coverage_min", r.coverage_min}, {"frames", frames}};
  j["table_iou_min"] = r.table_iou_min ? nlohmann::json(*r.table_iou_min) : nlohmann::json(nullptr);
  return j;
}

}  // namespace seeksim::scenarios
