#pragma once
// `seeksim bench interact`: the whole closed loop of a scripted session at
// 640x480 (physics, render, the scoring pass, sensor model, pointing-hand
// tracker, state machine, feedback drawing, its PNG frames and MP4 written to a
// temporary folder and removed after), beside the bare render rate of the
// scenario's scene and camera at the same size, measured alone just before the
// session. Goal (issue 19): the whole loop at 15 frames per second or more.
// Detection plus interaction alone is the second figure.

#include <nlohmann/json.hpp>
#include <string>

#include "scenarios/interaction/interaction_session.h"

namespace seeksim::scenarios {

struct InteractBenchmarkOptions {
  std::string scenario = "pointing_heat_mug";
  int width = 640, height = 480;
  double goal_fps = 15;
  bool pipelined = true;  // InteractionRunOptions::pipelined
};

struct InteractBenchmarkResult {
  InteractionResult session;
  // The scene's bare render at the session's size, measured alone before the session (the loop's
  // own render times, session.render_ms, share the cores with the detection when pipelined).
  double bare_render_fps = 0;
  double ratio = 0;       // whole-loop fps / bare_render_fps
  bool goal_met = false;  // session.loop_fps >= goal_fps
};

InteractBenchmarkResult RunInteractBenchmark(const InteractBenchmarkOptions& options);
std::string FormatInteractBenchmark(const InteractBenchmarkResult& r, const InteractBenchmarkOptions& o);
nlohmann::json InteractBenchmarkJson(const InteractBenchmarkResult& r, const InteractBenchmarkOptions& o);

}  // namespace seeksim::scenarios
