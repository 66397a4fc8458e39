#pragma once
// `seeksim bench sweep-point`: one 100-trial green-box sweep point (the unit of
// `seeksim tune`), its wall time against the one-minute goal, and against the
// bare render cost of as many snapshots, measured in the same run; then the
// same trials again with every sensor read on every candidate (no sensor
// order): the detector's time per snapshot with the order against without,
// and whether every trial ended the same.

#include <nlohmann/json.hpp>
#include <string>

namespace seeksim::scenarios {

struct SweepPointBenchmarkOptions {
  std::string scenario = "st12_green_box";
  int trials = 100;
  std::string model_dir;  // empty = the scenario's
};

struct SweepPointBenchmarkResult {
  int trials = 0, snapshots = 0;
  double wall_s = 0;
  // The bare render of the scenario's scene at its size, per frame: measured before the trials and
  // after them, and their mean, the baseline (the machine's speed drifts over a minute's run).
  double bare_render_ms_before = 0, bare_render_ms_after = 0, bare_render_ms = 0;
  double ratio_to_bare = 0;        // wall / (snapshots x bare render)
  double training_s = 0;           // resolving the detector before the clock starts (training it on a build's first run)
  double goal_s = 60;
  bool goal_met = false;
  std::string sensor_order;        // the model's, as names
  int settled_early = 0;           // looks settled before every sensor read
  double detection_ms_per_snapshot = 0;            // with the sensor order
  double all_sensors_detection_ms_per_snapshot = 0;  // every sensor on every candidate
  int all_sensors_snapshots = 0;
  double all_sensors_wall_s = 0;
  double sensor_time_ratio = 0;    // detection per snapshot, ordered / all sensors
  bool outcomes_identical = false; // every trial: status, snapshots, verdict, estimate and error the same
  int trials_differing = 0;
};

SweepPointBenchmarkResult RunSweepPointBenchmark(const SweepPointBenchmarkOptions& options);
std::string FormatSweepPointBenchmark(const SweepPointBenchmarkResult& result);
nlohmann::json SweepPointBenchmarkJson(const SweepPointBenchmarkResult& result);

}  // namespace seeksim::scenarios
