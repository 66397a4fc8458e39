#include "sim/json_fields.h"

#include <cmath>
#include <set>
#include <sstream>
#include <vector>

#include "sim/check.h"
#include "sim/files.h"

namespace seeksim::json {
namespace {

template <typename Json>
Json ParseChecked(const std::string& text, const std::string& source) {
  // One set of keys per open object; a key seen twice in the same object is an error.
  std::vector<std::set<std::string>> open;
  std::string repeated;
  auto callback = [&](int, nlohmann::json::parse_event_t event, Json& parsed) {
    using E = nlohmann::json::parse_event_t;
    if (event == E::object_start) open.emplace_back();
    if (event == E::object_end && !open.empty()) open.pop_back();
    if (event == E::key && !open.empty() && !open.back().insert(parsed.template get<std::string>()).second &&
        repeated.empty()) {
      repeated = parsed.template get<std::string>();
    }
    return true;
  };
  Json j;
  try {
    j = Json::parse(text, callback);
  } catch (const nlohmann::json::exception& e) {
    SEEKSIM_THROW(source << ": not valid JSON: " << e.what());
  }
  SEEKSIM_THROW_UNLESS(repeated.empty(), source << ": field '" << repeated << "' appears twice in one object");
  return j;
}

std::string Kind(const nlohmann::json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "a list";
  return "an object";
}

}  // namespace

std::string Shown(const nlohmann::json& value) {
  if (value.is_number_float()) return ExactNumber(value.get<double>());
  if (value.is_number() || value.is_string() || value.is_boolean() || value.is_null()) return value.dump();
  return Kind(value);
}

nlohmann::json Parse(const std::string& text, const std::string& source) { return ParseChecked<nlohmann::json>(text, source); }
nlohmann::ordered_json ParseOrdered(const std::string& text, const std::string& source) {
  return ParseChecked<nlohmann::ordered_json>(text, source);
}
nlohmann::json ReadFile(const std::string& path, const std::string& what) { return Parse(sim::ReadTextFile(path, what), path); }
nlohmann::ordered_json ReadOrderedFile(const std::string& path, const std::string& what) {
  return ParseOrdered(sim::ReadTextFile(path, what), path);
}

void CheckKeys(const nlohmann::json& object, std::initializer_list<const char*> allowed, const std::string& where) {
  SEEKSIM_THROW_UNLESS(object.is_object(), where << ": must be an object, not " << Kind(object));
  const std::set<std::string> keys(allowed.begin(), allowed.end());
  for (const auto& [key, value] : object.items()) {
    if (keys.count(key)) continue;
    std::ostringstream known;
    for (const char* k : allowed) known << (known.tellp() ? ", " : "") << k;
    SEEKSIM_THROW(where << ": unknown field '" << key << "' (known: " << known.str() << ")");
  }
}

const nlohmann::json& Field(const nlohmann::json& object, const std::string& key, const std::string& where) {
  SEEKSIM_THROW_UNLESS(object.is_object(), where << ": must be an object, not " << Kind(object));
  const auto it = object.find(key);
  SEEKSIM_THROW_UNLESS(it != object.end(), where << ": field '" << key << "' is missing");
  return *it;
}

const nlohmann::json& Object(const nlohmann::json& object, const std::string& key, const std::string& where) {
  const nlohmann::json& v = Field(object, key, where);
  SEEKSIM_THROW_UNLESS(v.is_object(), where << ": field '" << key << "' must be an object, not " << Kind(v));
  return v;
}

const nlohmann::json& Array(const nlohmann::json& object, const std::string& key, int size, const std::string& where) {
  const nlohmann::json& v = Field(object, key, where);
  SEEKSIM_THROW_UNLESS(v.is_array(), where << ": field '" << key << "' must be a list, not " << Kind(v));
  SEEKSIM_THROW_UNLESS(size < 0 || static_cast<int>(v.size()) == size,
                       where << ": field '" << key << "' must hold " << size << " entries, not " << v.size());
  return v;
}

double NumberIn(const nlohmann::json& value, double lo, double hi, const std::string& what) {
  SEEKSIM_THROW_UNLESS(value.is_number(), what << " = " << Shown(value) << " is not a number");
  const double v = value.get<double>();
  SEEKSIM_THROW_UNLESS(std::isfinite(v), what << " = " << Shown(value) << " is not finite");
  SEEKSIM_THROW_UNLESS(v >= lo && v <= hi, what << " = " << Shown(value) << " is outside [" << ExactNumber(lo) << ", " << ExactNumber(hi) << "]");
  return v;
}

double NumberIn(const nlohmann::json& object, const std::string& key, double lo, double hi, const std::string& where) {
  return NumberIn(Field(object, key, where), lo, hi, where + ": field '" + key + "'");
}

double NumberAbove(const nlohmann::json& object, const std::string& key, double lo, double hi, const std::string& where) {
  const double v = NumberIn(object, key, lo, hi, where);
  SEEKSIM_THROW_UNLESS(v > lo, where << ": field '" << key << "' = " << ExactNumber(v) << " must be > " << ExactNumber(lo));
  return v;
}

double NumberOr(const nlohmann::json& object, const std::string& key, double fallback, double lo, double hi,
                const std::string& where) {
  SEEKSIM_THROW_UNLESS(object.is_object(), where << ": must be an object, not " << Kind(object));
  return object.contains(key) ? NumberIn(object, key, lo, hi, where) : fallback;
}

std::int64_t IntegerIn(const nlohmann::json& object, const std::string& key, std::int64_t lo, std::int64_t hi,
                       const std::string& where) {
  const nlohmann::json& v = Field(object, key, where);
  SEEKSIM_THROW_UNLESS(v.is_number_integer(), where << ": field '" << key << "' = " << Shown(v) << " is not a whole number");
  bool in = false;
  if (v.is_number_unsigned()) {
    const std::uint64_t u = v.get<std::uint64_t>();
    in = hi >= 0 && u <= static_cast<std::uint64_t>(hi) && (lo <= 0 || u >= static_cast<std::uint64_t>(lo));
  } else {
    in = v.get<std::int64_t>() >= lo && v.get<std::int64_t>() <= hi;
  }
  SEEKSIM_THROW_UNLESS(in, where << ": field '" << key << "' = " << Shown(v) << " is outside [" << lo << ", " << hi << "]");
  return v.get<std::int64_t>();
}

std::uint64_t Seed(const nlohmann::json& object, const std::string& key, const std::string& where) {
  const nlohmann::json& v = Field(object, key, where);
  SEEKSIM_THROW_UNLESS(v.is_number_unsigned() || (v.is_number_integer() && v.get<std::int64_t>() >= 0),
                       where << ": field '" << key << "' = " << Shown(v) << " must be a whole number in [0, 18446744073709551615]");
  return v.get<std::uint64_t>();
}

std::string String(const nlohmann::json& object, const std::string& key, const std::string& where) {
  const nlohmann::json& v = Field(object, key, where);
  SEEKSIM_THROW_UNLESS(v.is_string() && !v.get<std::string>().empty(),
                       where << ": field '" << key << "' must be a non-empty string, not " << Shown(v));
  return v.get<std::string>();
}

}  // namespace seeksim::json
