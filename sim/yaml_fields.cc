#include "sim/yaml_fields.h"

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "sim/check.h"
#include "sim/files.h"

namespace seeksim::yaml {
namespace {

const YAML::Node Required(const YAML::Node& map, const std::string& key, const std::string& where) {
  SEEKSIM_THROW_UNLESS(map.IsMap(), where << ": must be a map, not " << Shown(map));
  const YAML::Node n = map[key];
  SEEKSIM_THROW_UNLESS(n, where << ": field '" << key << "' is missing");
  return n;
}

}  // namespace

YAML::Node LoadFile(const std::string& path) {
  const std::string text = sim::ReadTextFile(path, "YAML file");
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    SEEKSIM_THROW(path << ": not valid YAML (line " << e.mark.line + 1 << ", column " << e.mark.column + 1 << "): " << e.msg);
  }
}

std::string Shown(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

double ScalarNumber(const YAML::Node& n, const std::string& what) {
  double v = 0;
  SEEKSIM_THROW_UNLESS(n.IsScalar() && YAML::convert<double>::decode(n, v), what << " = " << Shown(n) << " is not a number");
  SEEKSIM_THROW_UNLESS(std::isfinite(v), what << " = " << v << " is not finite");
  return v;
}

void CheckKeys(const YAML::Node& map, std::initializer_list<const char*> allowed, const std::string& where) {
  CheckKeys(map, std::vector<std::string>(allowed.begin(), allowed.end()), where);
}

void CheckKeys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& where) {
  SEEKSIM_THROW_UNLESS(map.IsMap(), where << ": must be a map, not " << Shown(map));
  const std::set<std::string> keys(allowed.begin(), allowed.end());
  std::set<std::string> seen;
  for (const auto& kv : map) {
    SEEKSIM_THROW_UNLESS(kv.first.IsScalar(), where << ": a field name must be a plain name, not " << Shown(kv.first));
    const std::string key = kv.first.Scalar();
    SEEKSIM_THROW_UNLESS(seen.insert(key).second, where << ": field '" << key << "' appears twice");
    if (keys.count(key)) continue;
    std::ostringstream known;
    for (const std::string& k : allowed) known << (known.tellp() ? ", " : "") << k;
    SEEKSIM_THROW(where << ": unknown field '" << key << "' (known: " << known.str() << ")");
  }
}

double Number(const YAML::Node& map, const std::string& key, const std::string& where) {
  return ScalarNumber(Required(map, key, where), where + ": field '" + key + "'");
}

double NumberIn(const YAML::Node& map, const std::string& key, double lo, double hi, const std::string& where) {
  const double v = Number(map, key, where);
  SEEKSIM_THROW_UNLESS(v >= lo && v <= hi, where << ": field '" << key << "' = " << ExactNumber(v) << " is outside [" << ExactNumber(lo) << ", " << ExactNumber(hi) << "]");
  return v;
}

double NumberOr(const YAML::Node& map, const std::string& key, double fallback, double lo, double hi,
                const std::string& where) {
  SEEKSIM_THROW_UNLESS(map.IsMap(), where << ": must be a map, not " << Shown(map));
  return map[key] ? NumberIn(map, key, lo, hi, where) : fallback;
}

int IntegerIn(const YAML::Node& map, const std::string& key, int lo, int hi, const std::string& where) {
  const double v = Number(map, key, where);
  SEEKSIM_THROW_UNLESS(v >= lo && v <= hi, where << ": field '" << key << "' = " << ExactNumber(v) << " is outside [" << lo << ", " << hi << "]");
  SEEKSIM_THROW_UNLESS(v == std::floor(v), where << ": field '" << key << "' = " << ExactNumber(v) << " is not a whole number");
  return static_cast<int>(v);
}

int IntegerOr(const YAML::Node& map, const std::string& key, int fallback, int lo, int hi, const std::string& where) {
  SEEKSIM_THROW_UNLESS(map.IsMap(), where << ": must be a map, not " << Shown(map));
  return map[key] ? IntegerIn(map, key, lo, hi, where) : fallback;
}

std::string String(const YAML::Node& map, const std::string& key, const std::string& where) {
  const YAML::Node n = Required(map, key, where);
  SEEKSIM_THROW_UNLESS(n.IsScalar() && !n.Scalar().empty(), where << ": field '" << key << "' must be a non-empty string, not " << Shown(n));
  return n.Scalar();
}

std::string StringOr(const YAML::Node& map, const std::string& key, const std::string& fallback, const std::string& where) {
  SEEKSIM_THROW_UNLESS(map.IsMap(), where << ": must be a map, not " << Shown(map));
  return map[key] ? String(map, key, where) : fallback;
}

std::pair<double, double> Range(const YAML::Node& map, const std::string& key, const std::string& where) {
  const YAML::Node n = Required(map, key, where);
  const std::string what = where + ": field '" + key + "'";
  SEEKSIM_THROW_UNLESS(n.IsSequence() && n.size() == 2, what << " must be [min, max], not " << Shown(n));
  const double lo = ScalarNumber(n[0], what + "[0]"), hi = ScalarNumber(n[1], what + "[1]");
  SEEKSIM_THROW_UNLESS(lo <= hi, what << " = [" << lo << ", " << hi << "] must have min <= max");
  return {lo, hi};
}

Eigen::Vector3d Vector3(const YAML::Node& value, const std::string& what) {
  SEEKSIM_THROW_UNLESS(value.IsSequence() && value.size() == 3, what << " must be [x, y, z], not " << Shown(value));
  return Eigen::Vector3d(ScalarNumber(value[0], what + "[0]"), ScalarNumber(value[1], what + "[1]"), ScalarNumber(value[2], what + "[2]"));
}

Eigen::Vector3d Vector3(const YAML::Node& map, const std::string& key, const std::string& where) {
  return Vector3(Required(map, key, where), where + ": field '" + key + "'");
}

std::vector<std::string> Strings(const YAML::Node& map, const std::string& key, const std::string& where) {
  SEEKSIM_THROW_UNLESS(map.IsMap(), where << ": must be a map, not " << Shown(map));
  std::vector<std::string> out;
  const YAML::Node n = map[key];
  if (!n) return out;
  SEEKSIM_THROW_UNLESS(n.IsSequence(), where << ": field '" << key << "' must be a list of names, not " << Shown(n));
  for (size_t i = 0; i < n.size(); ++i) {
    SEEKSIM_THROW_UNLESS(n[i].IsScalar() && !n[i].Scalar().empty(),
                         where << ": field '" << key << "'[" << i << "] must be a name, not " << Shown(n[i]));
    out.push_back(n[i].Scalar());
  }
  return out;
}

std::vector<double> Numbers(const YAML::Node& map, const std::string& key, double lo, double hi, const std::string& where) {
  SEEKSIM_THROW_UNLESS(map.IsMap(), where << ": must be a map, not " << Shown(map));
  std::vector<double> out;
  const YAML::Node n = map[key];
  if (!n) return out;
  SEEKSIM_THROW_UNLESS(n.IsSequence(), where << ": field '" << key << "' must be a list of numbers, not " << Shown(n));
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string at = where + ": field '" + key + "'[" + std::to_string(i) + "]";
    const double v = ScalarNumber(n[i], at);
    SEEKSIM_THROW_UNLESS(v >= lo && v <= hi, at << " = " << ExactNumber(v) << " is outside [" << ExactNumber(lo) << ", " << ExactNumber(hi) << "]");
    out.push_back(v);
  }
  return out;
}

bool BooleanOr(const YAML::Node& map, const std::string& key, bool fallback, const std::string& where) {
  SEEKSIM_THROW_UNLESS(map.IsMap(), where << ": must be a map, not " << Shown(map));
  if (!map[key]) return fallback;
  const YAML::Node n = map[key];
  SEEKSIM_THROW_UNLESS(n.IsScalar() && (n.Scalar() == "true" || n.Scalar() == "false"),
                       where << ": field '" << key << "' must be true or false, not " << Shown(n));
  return n.Scalar() == "true";
}

}  // namespace seeksim::yaml
