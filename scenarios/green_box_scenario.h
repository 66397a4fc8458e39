#pragma once
// A green-box search experiment (seed 001) as a scenario file (`kind: green_box`):
// the trials, the randomization of the box, luminosity, clutter and a green
// distractor, the camera, the search's parameters and injected faults.
// scenarios/library/st12_green_box.yaml is the commented example; every field
// is validated with the file, the field and the value named.

#include <yaml-cpp/yaml.h>

#include <string>

#include "scenarios/green_box_trials.h"

namespace seeksim::scenarios {

// A shipped scenario's name or a YAML file of kind green_box.
GreenBoxTrialOptions LoadGreenBoxScenario(const std::string& name_or_path);
GreenBoxTrialOptions GreenBoxScenarioFromYaml(const YAML::Node& root, const std::string& file);

}  // namespace seeksim::scenarios
