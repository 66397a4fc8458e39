#pragma once
// Sections that several kinds of scenario file share, read with the same
// field readers (sim/yaml_fields.h) and the same errors.

#include <yaml-cpp/yaml.h>

#include <string>

#include "sim/fault_injection.h"

namespace seeksim::scenarios {

// `faults:` a map of fault name to level (sim/fault_injection.h lists them); absent = none.
sim::FaultOptions ReadFaults(const YAML::Node& root, const std::string& where);
// `sensor_noise:` a preset (none | xtion | st_mc33) or a preset file (.yaml, as `seeksim fit-noise --out`
// writes), found relative to `directory` (the scenario file's). Returns the preset's name or the file's
// path for sim::SensorNoiseOptions::FromName; a file that does not load is refused here.
std::string ReadSensorNoise(const YAML::Node& root, const std::string& fallback, const std::string& where,
                            const std::string& directory = "");

}  // namespace seeksim::scenarios
