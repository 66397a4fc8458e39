#include "sim/option_schema_json.h"

#include <cmath>

#include "sim/check.h"

namespace seeksim::options {

void PutValueJson(nlohmann::json& out, const FieldInfo& info, const Value& value) {
  SEEKSIM_THROW_UNLESS(value.size() == (info.kind == FieldKind::kGrid ? 2u : 1u),
                       "setting " << info.name << ": " << value.size() << " numbers for its value");
  switch (info.kind) {
    case FieldKind::kInteger: out[info.name] = std::llround(value[0]); break;
    case FieldKind::kNumber: out[info.name] = value[0]; break;
    case FieldKind::kBoolean: out[info.name] = value[0] != 0; break;
    case FieldKind::kChoice: {
      const auto k = static_cast<size_t>(std::llround(value[0]));
      SEEKSIM_THROW_UNLESS(k < info.choices.size(), "setting " << info.name << ": choice " << value[0] << " is not one of its " << info.choices.size());
      out[info.name] = info.choices[k];
      break;
    }
    case FieldKind::kGrid:
      SEEKSIM_THROW_UNLESS(info.tune.size() == 2, "setting " << info.name << ": a grid needs two tune names");
      out[info.tune[0]] = std::llround(value[0]);
      out[info.tune[1]] = std::llround(value[1]);
      break;
  }
}

}  // namespace seeksim::options
