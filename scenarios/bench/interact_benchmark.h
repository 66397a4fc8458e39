#pragma once
// `seeksim bench interact`: the rate of detection plus interaction (the
// pointing-hand tracker and the state machine, per camera frame) over a whole
// scripted session at 640x480, beside the bare render rate of the same frames
// measured in the same run. Goal (issue 5): 15 frames per second or more.

#include <nlohmann/json.hpp>
#include <string>

#include "scenarios/interaction/interaction_session.h"

namespace seeksim::scenarios {

struct InteractBenchmarkOptions {
  std::string scenario = "pointing_heat_mug";
  int width = 640, height = 480;
  double goal_fps = 15;
};

struct InteractBenchmarkResult {
  InteractionResult session;
  double ratio = 0;       // detection-plus-interaction fps / bare render fps
  bool goal_met = false;  // fps >= goal_fps
};

InteractBenchmarkResult RunInteractBenchmark(const InteractBenchmarkOptions& options);
std::string FormatInteractBenchmark(const InteractBenchmarkResult& r, const InteractBenchmarkOptions& o);
nlohmann::json InteractBenchmarkJson(const InteractBenchmarkResult& r, const InteractBenchmarkOptions& o);

}  // namespace seeksim::scenarios
