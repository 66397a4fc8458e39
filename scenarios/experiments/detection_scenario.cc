#include "scenarios/experiments/detection_scenario.h"

#include <algorithm>
#include <filesystem>

#include "scenarios/experiments/scenario_fields.h"
#include "scenarios/experiments/scenario_file.h"
#include "scenarios/experiments/target_scene_file.h"
#include "sim/check.h"
#include "sim/yaml_fields.h"

namespace seeksim::scenarios {
namespace {

DetectionScenario ParseDetection(const YAML::Node& root, const std::string& w) {
  DetectionScenario s;
  s.name = std::filesystem::path(w).stem().string();
  yaml::CheckKeys(root, {"kind", "target", "seed", "trials", "absent_rate", "width", "height", "sensor_noise", "order",
                         "views", "second_look", "faults"},
                  w);
  const std::string kind = yaml::String(root, "kind", w);
  SEEKSIM_THROW_UNLESS(kind == "detection", w << ": field 'kind' = '" << kind << "' must be 'detection'");
  s.target = yaml::String(root, "target", w);
  const std::vector<std::string> targets = TargetSceneNames();
  if (std::find(targets.begin(), targets.end(), s.target) == targets.end()) {
    std::string known;
    for (const std::string& n : targets) known += (known.empty() ? "" : ", ") + n;
    SEEKSIM_THROW(w << ": field 'target' = '" << s.target << "' must be a target with a scene (" << known << ")");
  }
  s.seed = static_cast<std::uint64_t>(yaml::IntegerOr(root, "seed", 1, 0, 2147483647, w));
  s.trials = yaml::IntegerOr(root, "trials", s.trials, 1, 100000, w);
  s.absent_rate = yaml::NumberOr(root, "absent_rate", s.absent_rate, 0, 1, w);
  s.width = yaml::IntegerOr(root, "width", s.width, 16, 1280, w);
  s.height = yaml::IntegerOr(root, "height", s.height, 16, 960, w);
  s.noise = ReadSensorNoise(root, s.noise, w, std::filesystem::path(w).parent_path().string());
  s.order_file = yaml::StringOr(root, "order", "", w);
  if (!s.order_file.empty() && std::filesystem::path(s.order_file).is_relative()) {
    // An order file is found beside the scenario file first.
    const std::filesystem::path beside = std::filesystem::path(w).parent_path() / s.order_file;
    if (std::filesystem::is_regular_file(beside)) s.order_file = beside.string();
  }
  s.views = yaml::IntegerOr(root, "views", s.views, 1, 20, w);
  s.second_look = yaml::BooleanOr(root, "second_look", s.second_look, w);
  s.faults = ReadFaults(root, w);
  return s;
}

}  // namespace

DetectionScenario DetectionScenarioFromYaml(const YAML::Node& root, const std::string& file) {
  return ParseScenario(root, file, ParseDetection);
}

DetectionScenario LoadDetectionScenario(const std::string& name_or_path) {
  const ScenarioFile f = OpenScenario(name_or_path, "detection");
  DetectionScenario s = DetectionScenarioFromYaml(f.root, f.file);
  s.name = f.name;
  return s;
}

}  // namespace seeksim::scenarios
