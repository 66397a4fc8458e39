#pragma once
// A scripted pointing session in closed loop (seed 000 section VII): the wrist
// camera moves to the scenario's view; then, frame by frame in simulated time,
// the human's hand follows its keyframes, the camera's RGB-D frame (sensor
// model applied) goes through pointing-hand detection, the ray from the
// detected fingertip drives the interaction state machine, and the feedback
// view is drawn. The same state machine fed with the script's ground-truth ray
// gives the time the script implies (expected_time_s), for scoring only.

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "planner/interaction_state_machine.h"
#include "scenarios/experiments/interaction_scenario.h"

namespace seeksim::scenarios {

struct InteractionRunOptions {
  std::string out;           // directory for frames/, feedback.mp4, session.json; empty = write nothing
  bool write_frames = true;  // the feedback view as a PNG sequence (with out)
  bool write_video = true;   // ... and as an MP4 (with out)
  int width = 0, height = 0; // override the scenario's resolution; 0 = the scenario's
  // Frame k + 1's physics, render and sensor model run while frame k is detected; the results are
  // the serial run's (false: one frame after the other).
  bool pipelined = true;
};

// A frame's hand is in view when its palm and finger show at least this many pixels at 640x480.
constexpr int kVisibleHandPixels = 1500;

struct InteractionFrame {
  double time_s = 0;
  bool detected = false;
  bool tracking = false;                // segmented in the region of interest around the last hand
  int state = 1;
  std::string pointed;                  // the object the ray points at, "" for none
  int hand_pixels = 0;                  // pixels showing the palm or the finger (scoring only)
  double fingertip_error_m = NAN;       // detection vs ground truth (scoring only)
  double direction_error_deg = NAN;
};

// The pointing direction's error, detection against the hand's truth, over the frames with a detection
// (scoring only): how many, their median and 95th percentile (NaN where there are none).
struct DirectionErrors {
  int frames = 0;
  double median_deg = NAN, p95_deg = NAN;
};

struct InteractionResult {
  std::string scenario, file;
  std::string world_model;              // where the world model came from: ground_truth | detection
  std::uint64_t seed = 0;
  int width = 0, height = 0;
  std::optional<std::string> command;   // emitted by the session
  std::optional<double> command_time_s;
  std::optional<std::string> expected_command;  // what the script implies (ground-truth ray)
  std::optional<double> expected_time_s;
  std::string scenario_expects;         // the scenario's expect.command ("" = none)
  std::vector<int> states;              // visited, in order
  std::vector<planner::InteractionTransition> transitions;
  std::vector<InteractionFrame> frames;
  planner::WorldModel world;            // as the interaction left it
  // The world model the session started with, each object's distance from its true centre (scoring;
  // the table: the height error of its plane; NaN for objects the truth does not name).
  std::vector<std::pair<planner::WorldObject, double>> world_model_errors;
  // Objects the perceived world model lacks (not detected and not in perception.map); a session that
  // needs one cannot pass.
  std::vector<std::string> missing_objects;
  // Wall-clock rates of the closed loop (this machine):
  double render_ms = 0;     // median bare render (RGB-D, no labels)
  double detect_ms = 0;     // median scene graph + pointing-hand detection (graph::PointingTracker)
  double interact_ms = 0;   // median state-machine update
  double fps = 0;           // detection plus interaction, frames per second (1000 / (detect + interact))
  double render_fps = 0;    // bare render rate
  double loop_fps = 0;      // the whole simulated loop with physics, rendering, drawing and writing
  int detected_frames = 0;
  // Frames in which the palm and finger show at least kVisibleHandPixels (at 640x480; scaled with the
  // image's area), and of those, the frames in which the hand was detected (scoring only).
  int visible_frames = 0, detected_in_visible = 0;
  double median_fingertip_error_m = NAN;
  DirectionErrors direction_errors;                  // over the session
  std::map<int, DirectionErrors> direction_errors_by_state;  // by the state each frame ended in
  // Whether the session did what the scenario expects (the command, within 0.2 s of expected_time_s).
  bool passed = false;
};

InteractionResult RunInteraction(const InteractionScenario& scenario, const InteractionRunOptions& options, std::ostream& log);

std::string FormatInteraction(const InteractionResult& result);
nlohmann::json InteractionJson(const InteractionResult& result);
// The direction error over the session and by state: lines of a table, and JSON (direction_error_deg_median,
// direction_error_deg_p95, by_state: each state's number to its name, frames, median and p95).
std::string FormatDirectionErrors(const InteractionResult& result);
nlohmann::json DirectionErrorsJson(const InteractionResult& result);

}  // namespace seeksim::scenarios
