#include "detector/graph/constraint_params.h"

#include <cmath>

#include "sim/check.h"

namespace seeksim::detector::graph::internal {

double Number(const YAML::Node& e, const std::string& key, const std::string& where) {
  SEEKSIM_THROW_UNLESS(e[key], where << ": field '" << key << "' is missing");
  try {
    const double v = e[key].as<double>();
    SEEKSIM_THROW_UNLESS(std::isfinite(v), where << ": field '" << key << "' = " << v << " is not finite");
    return v;
  } catch (const YAML::Exception&) {
    SEEKSIM_THROW(where << ": field '" << key << "' is not a number");
  }
}

std::pair<double, double> Range(const YAML::Node& e, const std::string& key, const std::string& where) {
  SEEKSIM_THROW_UNLESS(e[key], where << ": field '" << key << "' is missing");
  SEEKSIM_THROW_UNLESS(e[key].IsSequence() && e[key].size() == 2,
                       where << ": field '" << key << "' must be [min, max]");
  const double lo = e[key][0].as<double>(), hi = e[key][1].as<double>();
  SEEKSIM_THROW_UNLESS(std::isfinite(lo) && std::isfinite(hi) && lo <= hi,
                       where << ": field '" << key << "' = [" << lo << ", " << hi << "] must have min <= max");
  return {lo, hi};
}

Eigen::Vector3d Vector(const YAML::Node& e, const std::string& key, const std::string& where) {
  SEEKSIM_THROW_UNLESS(e[key], where << ": field '" << key << "' is missing");
  SEEKSIM_THROW_UNLESS(e[key].IsSequence() && e[key].size() == 3,
                       where << ": field '" << key << "' must be [x, y, z]");
  const Eigen::Vector3d v(e[key][0].as<double>(), e[key][1].as<double>(), e[key][2].as<double>());
  SEEKSIM_THROW_UNLESS(v.allFinite(), where << ": field '" << key << "' is not finite");
  return v;
}

}  // namespace seeksim::detector::graph::internal
