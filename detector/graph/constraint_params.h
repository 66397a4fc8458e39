#pragma once
// Readers of constraint parameters from a template entry: the shared YAML field
// readers, which name the file and field (and value) of anything missing or malformed.

#include <utility>

#include "sim/yaml_fields.h"

namespace seeksim::detector::graph::internal {

using yaml::Number;
using yaml::Range;
inline Eigen::Vector3d Vector(const YAML::Node& entry, const std::string& key, const std::string& where) {
  return yaml::Vector3(entry, key, where);
}
inline bool In(double x, const std::pair<double, double>& r) { return x >= r.first && x <= r.second; }

}  // namespace seeksim::detector::graph::internal
