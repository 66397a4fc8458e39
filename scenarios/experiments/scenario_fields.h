#pragma once
// Sections that several kinds of scenario file share, read with the same
// field readers (sim/yaml_fields.h) and the same errors.

#include <yaml-cpp/yaml.h>

#include <string>

#include "sim/fault_injection.h"
#include "sim/option_schema.h"

namespace seeksim::scenarios {

// The rows that several kinds' option tables share, each with its one bound: the seed every draw of
// a run comes from, the trial count, and the image size (at most the shipped scenes' offscreen buffer,
// 1280 x 960, unless a kind renders larger).
inline constexpr options::Bounds kSeedBounds{0, 2147483647};
template <class O, class Access>
options::Field<O> SeedRow(Access access, std::string doc = "every random draw of the trials comes from this seed") {
  return options::IntegerField<O>(options::Info("seed", "--seed", std::move(doc)).In(kSeedBounds), access);
}
template <class O, class Access>
options::Field<O> TrialsRow(Access access, std::string doc = "closed-loop trials") {
  return options::IntegerField<O>(options::Info("trials", "--trials", std::move(doc)).In({1, 100000}), access);
}
template <class O, class Access>
options::Field<O> WidthRow(Access access, double max = 1280) {
  return options::IntegerField<O>(options::Info("width", "--width", "image width, pixels").In({16, max}), access);
}
template <class O, class Access>
options::Field<O> HeightRow(Access access, double max = 960) {
  return options::IntegerField<O>(options::Info("height", "--height", "image height, pixels").In({16, max}), access);
}

// `faults:` a map of fault name to level (sim/fault_injection.h lists them); absent = none.
sim::FaultOptions ReadFaults(const YAML::Node& root, const std::string& where);
// `sensor_noise:` a preset (none | xtion | st_mc33) or a preset file (.yaml, as `seeksim fit-noise --out`
// writes), found relative to `directory` (the scenario file's). Returns the preset's name or the file's
// path for sim::SensorNoiseOptions::FromName; a file that does not load is refused here.
std::string ReadSensorNoise(const YAML::Node& root, const std::string& fallback, const std::string& where,
                            const std::string& directory = "");

}  // namespace seeksim::scenarios
