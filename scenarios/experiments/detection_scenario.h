#pragma once
// Seed 000's target detection on random views as a scenario file
// (`kind: detection`): the target, how many frames show it and how many do
// not, the image size and sensor, the check order, views per trial, and
// injected faults. Each trial renders the target (or a background) as
// target_dataset.h randomizes it and runs the real detector; a lost frame or a
// failed detection is retried from a new view up to `views` times (a failed
// one from where its scene graph points, `second_look`).

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

#include "sim/fault_injection.h"
#include "sim/option_schema.h"

namespace seeksim::scenarios {

struct DetectionScenario {
  std::string name = "drawer_detection";
  std::string target = "handle_drawer";  // one of TargetSceneNames()
  std::uint64_t seed = 1;
  int trials = 20;
  double absent_rate = 0.0;               // fraction of trials without the target
  int width = 640, height = 480;
  std::string noise = "xtion";            // a preset (sim::NoisePresets) or a preset .yaml file
  std::string order_file;                 // check order JSON; empty = the template's file order
  std::string template_file;              // the target's template graph YAML; empty = the shipped one
  int views = 3;                          // views per trial (retries after a lost frame, second looks)
  bool second_look = true;                // after a view that finds nothing, look again where its graph points
  sim::FaultOptions faults;
};

// The option table of a detection scenario's settings (sim/option_schema.h): it reads the file and the
// command line's flags alike, and docs/scenarios.md shows it.
const options::Schema<DetectionScenario>& DetectionScenarioSchema();

DetectionScenario LoadDetectionScenario(const std::string& name_or_path);
DetectionScenario DetectionScenarioFromYaml(const YAML::Node& root, const std::string& file);

}  // namespace seeksim::scenarios
