#pragma once
// A settings table's values as JSON (sim/option_schema.h): every field under its name, so that what a
// table gains, the JSON shows without a list kept beside it. A number is a number, a boolean true or
// false, a choice its spelling; a grid's two numbers go under its tune names (initial_rows,
// initial_cols).

#include <nlohmann/json.hpp>

#include "sim/option_schema.h"

namespace seeksim::options {

// `value` of the field `info` into the object `out`.
void PutValueJson(nlohmann::json& out, const FieldInfo& info, const Value& value);

template <class Options>
nlohmann::json ToJson(const Schema<Options>& schema, const Options& options) {
  nlohmann::json out = nlohmann::json::object();
  for (const Field<Options>& f : schema.fields()) PutValueJson(out, f.info, f.get(options));
  return out;
}

}  // namespace seeksim::options
