#pragma once
// `seeksim bench segment` (issue 42): the plane segmentation's cells backend (CAPE-class,
// detector/graph/cell_planes.h) beside PCL's OrganizedMultiPlaneSegmentation, the reference, on the
// same frames in the same run: Table III's simulated views (the handle drawer's and the pointing
// hand's, each a new placement through the Xtion model) and the real frames of ../shared/real/ (the
// organized PCDs, the Kinect PNG pairs and the TUM frames; skipped, saying so, where the folder is
// absent). Each frame is segmented as its path segments it: simulated frames with the default
// options, captured ones with CapturedFrameSegmentation(); each backend's time is the median of
// `repeats` runs. Per frame: both times, each backend's plane coverage of the valid pixels, the median
// IoU of the reference's planes with their best-matching cells plane (0 where none overlaps), and on
// labelled frames each backend's table IoU.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace seeksim::scenarios {

struct SegmentBenchmarkOptions {
  int frames = 5;          // simulated views of each Table III target
  int repeats = 3;         // timed runs of each backend on each frame (the median counts)
  std::uint64_t seed = 1;
  std::string real_dir;    // ../shared/real; empty = beside the checkout, skipped where absent
  void Validate() const;
};

struct SegmentFrameResult {
  std::string frame;
  double cells_ms = 0, pcl_ms = 0;
  double cells_coverage = 0, pcl_coverage = 0;
  double plane_iou_median = 0;
  int cells_planes = 0, pcl_planes = 0;
  std::optional<double> cells_table_iou, pcl_table_iou;
};

struct SegmentBenchmarkResult {
  std::vector<SegmentFrameResult> frames;
  std::string real_dir;  // read, or empty where absent
  double cells_ms_median = 0, pcl_ms_median = 0, ratio = 0;  // ratio: cells / pcl
  double plane_iou_median = 0;                               // over the frames' medians
  std::optional<double> table_iou_min;                       // the cells backend's, over the labelled frames
  double coverage_min = 0;                                   // the cells backend's, over the real frames (all where none)
};

SegmentBenchmarkResult RunSegmentBenchmark(const SegmentBenchmarkOptions& options);
std::string FormatSegmentBenchmark(const SegmentBenchmarkResult& result);
// Keys: cells_ms_median, pcl_ms_median, ratio, plane_iou_median, table_iou_min, coverage_min, frames[].
nlohmann::json SegmentBenchmarkJson(const SegmentBenchmarkResult& result, const SegmentBenchmarkOptions& options);

}  // namespace seeksim::scenarios
