#pragma once
// Readers of the fields of the project's JSON inputs (detector models, check orders, datasets),
// the counterpart of yaml_fields.h. Every reader throws seeksim::Error naming `where` (the file and
// the path to the object, e.g. "out/model/model.json: box"), the field and the bad value.

#include <cstdint>
#include <initializer_list>
#include <string>

#include <nlohmann/json.hpp>

namespace seeksim::json {

// Parses a document; a syntax error or a key given twice in one object (parsers keep one of them
// silently) names `source`.
nlohmann::json Parse(const std::string& text, const std::string& source);
nlohmann::ordered_json ParseOrdered(const std::string& text, const std::string& source);
// sim::ReadTextFile (a regular file under the size limit) and then Parse; `what` names the file kind.
nlohmann::json ReadFile(const std::string& path, const std::string& what = "JSON file");
nlohmann::ordered_json ReadOrderedFile(const std::string& path, const std::string& what = "JSON file");

// Throws when `object` is not an object or has a key outside `allowed`.
void CheckKeys(const nlohmann::json& object, std::initializer_list<const char*> allowed, const std::string& where);
// The value of a required field.
const nlohmann::json& Field(const nlohmann::json& object, const std::string& key, const std::string& where);
// A required object or array (of `size` entries when size >= 0).
const nlohmann::json& Object(const nlohmann::json& object, const std::string& key, const std::string& where);
const nlohmann::json& Array(const nlohmann::json& object, const std::string& key, int size, const std::string& where);

// A finite number in [lo, hi]; `what` names it in full ("model.json: box: field 'length'").
double NumberIn(const nlohmann::json& value, double lo, double hi, const std::string& what);
double NumberIn(const nlohmann::json& object, const std::string& key, double lo, double hi, const std::string& where);
// A number > lo and <= hi (for sizes, focal lengths and other strictly positive quantities).
double NumberAbove(const nlohmann::json& object, const std::string& key, double lo, double hi, const std::string& where);
double NumberOr(const nlohmann::json& object, const std::string& key, double fallback, double lo, double hi,
                const std::string& where);
// A whole number in [lo, hi], given as an integer (3, not 3.0 or "3").
std::int64_t IntegerIn(const nlohmann::json& object, const std::string& key, std::int64_t lo, std::int64_t hi,
                       const std::string& where);
// A seed: a whole number in [0, 2^64 - 1].
std::uint64_t Seed(const nlohmann::json& object, const std::string& key, const std::string& where);
std::string String(const nlohmann::json& object, const std::string& key, const std::string& where);

// How a value is shown in a message: numbers exactly (2147483647, not 2.14748e+09), strings quoted.
std::string Shown(const nlohmann::json& value);

}  // namespace seeksim::json
