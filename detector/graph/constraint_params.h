#pragma once
// Readers of constraint parameters from a template entry; each names the
// file and field (and value) of anything missing or malformed.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <string>
#include <utility>

namespace seeksim::detector::graph::internal {

double Number(const YAML::Node& entry, const std::string& key, const std::string& where);
std::pair<double, double> Range(const YAML::Node& entry, const std::string& key, const std::string& where);
Eigen::Vector3d Vector(const YAML::Node& entry, const std::string& key, const std::string& where);
inline bool In(double x, const std::pair<double, double>& r) { return x >= r.first && x <= r.second; }

}  // namespace seeksim::detector::graph::internal
