#include "scenarios/experiments/detection_scenario.h"

#include <algorithm>
#include <filesystem>

#include "scenarios/experiments/scenario_fields.h"
#include "scenarios/experiments/scenario_file.h"
#include "scenarios/experiments/target_scene_file.h"
#include "sim/check.h"
#include "sim/yaml_fields.h"

namespace seeksim::scenarios {

const options::Schema<DetectionScenario>& DetectionScenarioSchema() {
  using O = DetectionScenario;
  using options::Info;
  static const options::Schema<O> schema({
      SeedRow<O>(&O::seed),
      TrialsRow<O>(&O::trials),
      options::NumberField<O>(Info("absent_rate", "--absent-rate", "fraction of trials with the target out of view (no detection should come)")
                                  .In({0, 1}),
                              &O::absent_rate),
      WidthRow<O>(&O::width),
      HeightRow<O>(&O::height),
      options::IntegerField<O>(Info("views", "--views", "views per trial: a lost frame is retried from a new view, up to this many")
                                   .In({1, 20}),
                               &O::views),
      options::BooleanField<O>(Info("second_look", "--second-look", "a view that finds nothing is followed by one from where its scene graph points"),
                               &O::second_look),
  });
  return schema;
}

namespace {

DetectionScenario ParseDetection(const YAML::Node& root, const std::string& w) {
  DetectionScenario s;
  s.name = std::filesystem::path(w).stem().string();
  DetectionScenarioSchema().Read(root, s, w, {"kind", "target", "sensor_noise", "order", "faults"});
  const std::string kind = yaml::String(root, "kind", w);
  SEEKSIM_THROW_UNLESS(kind == "detection", w << ": field 'kind' = '" << kind << "' must be 'detection'");
  s.target = yaml::String(root, "target", w);
  const std::vector<std::string> targets = TargetSceneNames();
  if (std::find(targets.begin(), targets.end(), s.target) == targets.end()) {
    std::string known;
    for (const std::string& n : targets) known += (known.empty() ? "" : ", ") + n;
    SEEKSIM_THROW(w << ": field 'target' = '" << s.target << "' must be a target with a scene (" << known << ")");
  }
  s.noise = ReadSensorNoise(root, s.noise, w, std::filesystem::path(w).parent_path().string());
  s.order_file = yaml::StringOr(root, "order", "", w);
  if (!s.order_file.empty() && std::filesystem::path(s.order_file).is_relative()) {
    // An order file is found beside the scenario file first.
    const std::filesystem::path beside = std::filesystem::path(w).parent_path() / s.order_file;
    if (std::filesystem::is_regular_file(beside)) s.order_file = beside.string();
  }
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
