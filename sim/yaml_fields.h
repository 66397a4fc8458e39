#pragma once
// Readers of the fields of human-edited YAML files (scenarios, template graphs,
// trajectories). Every reader throws seeksim::Error naming `where` (the file and
// the path to the map, e.g. "pointing_heat_mug.yaml: hand.keyframes[2]"), the
// field and the bad value.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace seeksim::yaml {

// Parses a file; a missing file or a syntax error names the file (and the line).
YAML::Node LoadFile(const std::string& path);

// Throws when `map` is not a map, has a key outside `allowed` (a typo must not be ignored) or has a
// key twice (YAML parsers keep one of them silently).
void CheckKeys(const YAML::Node& map, std::initializer_list<const char*> allowed, const std::string& where);
void CheckKeys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& where);

// A node as a message shows it: 'text', a list, a map, nothing.
std::string Shown(const YAML::Node& node);
// A scalar as a finite number; throws naming `what` (the file and field, or a flag) and the value.
double ScalarNumber(const YAML::Node& node, const std::string& what);

double Number(const YAML::Node& map, const std::string& key, const std::string& where);
// The number, which must lie in [lo, hi].
double NumberIn(const YAML::Node& map, const std::string& key, double lo, double hi, const std::string& where);
// `fallback` when the key is absent; otherwise as NumberIn.
double NumberOr(const YAML::Node& map, const std::string& key, double fallback, double lo, double hi,
                const std::string& where);
int IntegerIn(const YAML::Node& map, const std::string& key, int lo, int hi, const std::string& where);
int IntegerOr(const YAML::Node& map, const std::string& key, int fallback, int lo, int hi, const std::string& where);
std::string String(const YAML::Node& map, const std::string& key, const std::string& where);
std::string StringOr(const YAML::Node& map, const std::string& key, const std::string& fallback, const std::string& where);
// A [min, max] pair with min <= max.
std::pair<double, double> Range(const YAML::Node& map, const std::string& key, const std::string& where);
// An [x, y, z] list of finite numbers.
Eigen::Vector3d Vector3(const YAML::Node& map, const std::string& key, const std::string& where);
Eigen::Vector3d Vector3(const YAML::Node& value, const std::string& where);
// A list of strings (an absent key is an empty list).
std::vector<std::string> Strings(const YAML::Node& map, const std::string& key, const std::string& where);

// A list of numbers, each in [lo, hi] (an absent key is an empty list).
std::vector<double> Numbers(const YAML::Node& map, const std::string& key, double lo, double hi, const std::string& where);
// true or false; `fallback` when the key is absent.
bool BooleanOr(const YAML::Node& map, const std::string& key, bool fallback, const std::string& where);

}  // namespace seeksim::yaml
