#pragma once
// Readers of constraint parameters from a template entry: the shared YAML field
// readers, which name the file and field (and value) of anything missing or malformed.

#include <utility>

#include "sim/check.h"
#include "sim/yaml_fields.h"

namespace seeksim::detector::graph::internal {

using yaml::Number;
using yaml::Range;
inline Eigen::Vector3d Vector(const YAML::Node& entry, const std::string& key, const std::string& where) {
  return yaml::Vector3(entry, key, where);
}
inline bool In(double x, const std::pair<double, double>& r) { return x >= r.first && x <= r.second; }
// Every constraint refuses a field it does not read: a typo must not leave a default in force.
using yaml::CheckKeys;
// An angle tolerance in degrees, in (0, 90].
inline double AngleDeg(const YAML::Node& entry, const std::string& key, const std::string& where) {
  const double v = Number(entry, key, where);
  SEEKSIM_THROW_UNLESS(v > 0 && v <= 90, where << ": field '" << key << "' = " << v << " must be in (0, 90]");
  return v;
}
// A [min, max] range of lengths or distances: 0 <= min <= max.
inline std::pair<double, double> LengthRange(const YAML::Node& entry, const std::string& key, const std::string& where) {
  const std::pair<double, double> r = Range(entry, key, where);
  SEEKSIM_THROW_UNLESS(r.first >= 0, where << ": field '" << key << "' = [" << r.first << ", " << r.second << "] must not be negative");
  return r;
}
// A length or count that must be >= 0 (or > 0 when `positive`).
inline double Length(const YAML::Node& entry, const std::string& key, bool positive, const std::string& where) {
  const double v = Number(entry, key, where);
  SEEKSIM_THROW_UNLESS(positive ? v > 0 : v >= 0, where << ": field '" << key << "' = " << v << " must be " << (positive ? "> 0" : ">= 0"));
  return v;
}

}  // namespace seeksim::detector::graph::internal
