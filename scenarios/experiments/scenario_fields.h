#pragma once
// Sections that several kinds of scenario file share, read with the same
// field readers (sim/yaml_fields.h) and the same errors.

#include <yaml-cpp/yaml.h>

#include <string>

#include "sim/fault_injection.h"

namespace seeksim::scenarios {

// `faults:` a map of fault name to level (sim/fault_injection.h lists them); absent = none.
sim::FaultOptions ReadFaults(const YAML::Node& root, const std::string& where);
// `sensor_noise:` none | xtion.
std::string ReadSensorNoise(const YAML::Node& root, const std::string& fallback, const std::string& where);

}  // namespace seeksim::scenarios
