#pragma once
// A scripted pointing session (seed 000 section VII) as a YAML scenario file:
// the scene, the robot camera's view, the sensor, the world model's objects and
// functional areas, the state machine's parameters and the human's keyframes.
// See scenarios/library/pointing_heat_mug.yaml for a commented example; every
// field is validated with the file, the field and the value named.

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <map>
#include <string>
#include <vector>

#include "planner/interaction_state_machine.h"
#include "sim/option_schema.h"

namespace seeksim::scenarios {

struct AreaSpec {
  std::string object;   // a static object of the world model
  std::string verb;     // e.g. "heat"
  double margin = 0.0;  // m, grown on every side of the object's footprint
};

struct InteractionScenario {
  std::string file;   // where it was loaded from
  std::string name;   // the file's stem
  std::string scene = "baxter_pointing";
  std::uint64_t seed = 1;
  // The wrist camera's view: the arm moves there before the session; absent = the scene's keyframe.
  std::optional<Eigen::Vector3d> camera_eye_B, camera_look_at_B;
  std::string noise = "xtion";   // a preset (sim::NoisePresets) or a preset .yaml file
  int width = 640, height = 480;
  double frame_rate_hz = 15;
  double duration_s = 10;
  std::string world_model = "ground_truth";  // ground_truth | detection
  // world_model: detection. The robot first looks from these views (and then from the session's
  // camera view) with the person out of sight. A static object with a shipped template of its name
  // (the microwave) is perceived by it as a box behind the front it matches, `front_depths` deep
  // (m: a front does not show its depth; default_front_depth where the scenario gives none).
  struct View {
    Eigen::Vector3d eye_B, look_at_B;
  };
  std::vector<View> perception_views;
  std::map<std::string, double> front_depths;
  static constexpr double default_front_depth = 0.34;  // a microwave's
  // Static objects the robot knows from a stored map rather than perceives (world_model: detection);
  // each must be a static object. They enter the world model with source "map".
  std::vector<std::string> map_objects;
  std::string table = "table";               // the static object whose top is the drag plane
  std::vector<std::string> static_objects, tabletop_objects;
  std::vector<AreaSpec> areas;
  planner::InteractionOptions interaction;
  YAML::Node keyframes;          // the hand's keyframes, resolved against the world by the session
  double jitter_position_m = 0;  // per-frame hand jitter, standard deviation per axis
  double jitter_angle_deg = 0;   // ... of heading, tilt and roll
  std::string expected_command;  // what the session should emit; "" (expect.command: none) = no command

  // A shipped scenario's name (pointing_heat_mug) or a path to a YAML file.
  static InteractionScenario Load(const std::string& name_or_path);
  static InteractionScenario FromYaml(const YAML::Node& root, const std::string& file);

 private:
  static InteractionScenario Parse(const YAML::Node& root, const std::string& file);
};

// The option table of an interaction scenario's settings (sim/option_schema.h): it reads the file and
// the command line's flags alike, and docs/scenarios.md shows it.
const options::Schema<InteractionScenario>& InteractionScenarioSchema();

}  // namespace seeksim::scenarios
