#pragma once
// One way to find and open a scenario file, whatever the experiment: a shipped
// scenario's name (scenarios/library/NAME.yaml) or a path to a YAML file. The
// file's `kind` says which loader reads the rest:
//   interaction  a scripted pointing session (interaction_scenario.h)
//   green_box    seed 001's green-box search trials (green_box_scenario.h)
//   detection    seed 000's target detection on random views (detection_scenario.h)

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace seeksim::scenarios {

struct ScenarioFile {
  std::string file;   // the path it was read from
  std::string name;   // the file's stem
  std::string kind;   // the `kind` field
  YAML::Node root;
};

// The directory of the shipped scenarios: $SEEKSIM_SCENARIOS_DIR, else the source tree's scenarios/library.
std::string ScenarioDirectory();
// The shipped scenarios' names, sorted; of one kind when `kind` is given.
std::vector<std::string> ShippedScenarios(const std::string& kind = "");
// Resolves and parses the file and reads its `kind`; throws naming the name, the file or the field.
ScenarioFile OpenScenario(const std::string& name_or_path);
// As OpenScenario, and throws unless the kind is `kind`.
ScenarioFile OpenScenario(const std::string& name_or_path, const std::string& kind);

[[noreturn]] void ThrowMalformedScenario(const std::string& file, const YAML::Exception& e);

// Runs a kind's parser; yaml-cpp's own exceptions (odd node kinds the field readers did not catch)
// become one error naming the file and the line.
template <typename Parser>
auto ParseScenario(const YAML::Node& root, const std::string& file, Parser parse) -> decltype(parse(root, file)) {
  try {
    return parse(root, file);
  } catch (const YAML::Exception& e) {
    ThrowMalformedScenario(file, e);
  }
}

}  // namespace seeksim::scenarios
