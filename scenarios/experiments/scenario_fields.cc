#include "scenarios/experiments/scenario_fields.h"

#include <algorithm>
#include <filesystem>

#include "sim/check.h"
#include "sim/sensor_noise.h"
#include "sim/yaml_fields.h"

namespace seeksim::scenarios {

sim::FaultOptions ReadFaults(const YAML::Node& root, const std::string& where) {
  sim::FaultOptions faults;
  const YAML::Node f = root["faults"];
  if (!f) return faults;
  const std::string at = where + ": faults";
  SEEKSIM_THROW_UNLESS(f.IsMap(), at << ": must be a map of fault name to level");
  yaml::CheckKeys(f, {"depth_dropout", "depth_noise_scale", "colour_noise", "luminosity", "arm_position_mm",
                      "arm_angle_deg", "dropped_frame", "detector_exception"},
                  at);
  for (const auto& kv : f) {
    SEEKSIM_THROW_UNLESS(kv.first.IsScalar(), at << ": a fault name must be a plain name");
    const std::string name = kv.first.Scalar();
    faults.Set(name, yaml::Number(f, name, at), at);
  }
  return faults;
}

std::string ReadSensorNoise(const YAML::Node& root, const std::string& fallback, const std::string& where,
                            const std::string& directory) {
  const std::string noise = yaml::StringOr(root, "sensor_noise", fallback, where);
  if (sim::SensorNoiseOptions::IsPresetName(noise)) return noise;
  const std::filesystem::path file(noise);
  SEEKSIM_THROW_UNLESS(sim::SensorNoiseOptions::IsPresetFile(noise),
                       where << ": field 'sensor_noise' = '" << noise << "' must be " << sim::SensorNoiseOptions::PresetChoices());
  const std::string path = file.is_absolute() || directory.empty() ? noise : (std::filesystem::path(directory) / file).string();
  try {
    sim::SensorNoiseOptions::Load(path);  // refused here, naming the scenario, rather than mid-run
  } catch (const Error& e) {
    SEEKSIM_THROW(where << ": field 'sensor_noise': " << e.what());
  }
  return path;
}

}  // namespace seeksim::scenarios
