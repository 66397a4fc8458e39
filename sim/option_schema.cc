#include "sim/option_schema.h"

#include <cmath>
#include <sstream>

#include "sim/check.h"
#include "sim/yaml_fields.h"

namespace seeksim::options {
namespace {

std::string Join(const std::vector<std::string>& names, const char* last) {
  std::string list;
  for (size_t i = 0; i < names.size(); ++i) list += (i == 0 ? "" : i + 1 == names.size() ? last : ", ") + names[i];
  return list;
}

// The two numbers of a grid: [rows, cols] or "ROWSxCOLS".
Value GridNumbers(const YAML::Node& n, const std::string& what) {
  if (n.IsSequence()) {
    SEEKSIM_THROW_UNLESS(n.size() == 2, what << " must be [rows, cols], not " << n.size() << " number(s)");
    return {yaml::ScalarNumber(n[0], what + " rows"), yaml::ScalarNumber(n[1], what + " cols")};
  }
  SEEKSIM_THROW_UNLESS(n.IsScalar(), what << " = " << yaml::Shown(n) << " must be [rows, cols]");
  const std::string& s = n.Scalar();
  const size_t x = s.find('x');
  SEEKSIM_THROW_UNLESS(x != std::string::npos && x > 0 && x + 1 < s.size(),
                       what << " = '" << s << "' must be ROWSxCOLS, such as 2x3 ([rows, cols] in a file)");
  return {yaml::ScalarNumber(YAML::Node(s.substr(0, x)), what + " rows"), yaml::ScalarNumber(YAML::Node(s.substr(x + 1)), what + " cols")};
}

}  // namespace

bool Bounds::Contains(double v) const {
  return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
}

std::string Bounds::Text() const {
  return std::string(lo_open ? "(" : "[") + ExactNumber(lo) + ", " + ExactNumber(hi) + (hi_open ? ")" : "]");
}

void CheckNumber(const FieldInfo& info, double v, const std::string& what) {
  switch (info.kind) {
    case FieldKind::kBoolean:
      SEEKSIM_THROW_UNLESS(v == 0 || v == 1, what << " = " << ExactNumber(v) << " must be true or false");
      return;
    case FieldKind::kChoice:
      SEEKSIM_THROW_UNLESS(v >= 0 && v < static_cast<double>(info.choices.size()) && v == std::floor(v),
                           what << " = " << ExactNumber(v) << " must be " << Join(info.choices, " or "));
      return;
    case FieldKind::kGrid:
    case FieldKind::kInteger:
    case FieldKind::kNumber:
      SEEKSIM_THROW_UNLESS(info.bounds.Contains(v), what << " = " << ExactNumber(v) << " is outside " << info.bounds.Text());
      SEEKSIM_THROW_UNLESS(info.kind == FieldKind::kNumber || v == std::floor(v), what << " = " << ExactNumber(v) << " is not a whole number");
      return;
  }
}

void CheckValue(const FieldInfo& info, const Value& value, const std::string& what) {
  const size_t count = info.kind == FieldKind::kGrid ? 2 : 1;
  SEEKSIM_THROW_UNLESS(value.size() == count, what << " takes " << count << " number(s), not " << value.size());
  for (size_t k = 0; k < count; ++k) CheckNumber(info, value[k], count == 1 ? what : what + (k == 0 ? " rows" : " cols"));
}

Value ReadValue(const FieldInfo& info, const YAML::Node& node, const std::string& what) {
  Value value;
  switch (info.kind) {
    case FieldKind::kBoolean: {
      bool b = false;
      SEEKSIM_THROW_UNLESS(node.IsScalar() && YAML::convert<bool>::decode(node, b), what << " = " << yaml::Shown(node) << " must be true or false");
      value = {b ? 1.0 : 0.0};
      break;
    }
    case FieldKind::kChoice: {
      SEEKSIM_THROW_UNLESS(node.IsScalar(), what << " = " << yaml::Shown(node) << " must be " << Join(info.choices, " or "));
      for (size_t i = 0; i < info.choices.size(); ++i) {
        if (node.Scalar() == info.choices[i]) value = {static_cast<double>(i)};
      }
      SEEKSIM_THROW_UNLESS(!value.empty(), what << " = '" << node.Scalar() << "' must be " << Join(info.choices, " or "));
      break;
    }
    case FieldKind::kGrid: value = GridNumbers(node, what); break;
    case FieldKind::kInteger:
    case FieldKind::kNumber: value = {yaml::ScalarNumber(node, what)}; break;
  }
  CheckValue(info, value, what);
  return value;
}

std::string ShowValue(const FieldInfo& info, const Value& value) {
  switch (info.kind) {
    case FieldKind::kBoolean: return value[0] != 0 ? "true" : "false";
    case FieldKind::kChoice: return info.choices.at(static_cast<size_t>(value[0]));
    case FieldKind::kGrid: {
      // A stream, not `+`: gcc 12 at -O3 warns falsely (-Werror=restrict) on that concatenation inlined here.
      std::ostringstream text;
      text << "[" << ExactNumber(value[0]) << ", " << ExactNumber(value[1]) << "]";
      return text.str();
    }
    case FieldKind::kInteger:
    case FieldKind::kNumber: return ExactNumber(value[0]);
  }
  return "";
}

std::string ShowAllowed(const FieldInfo& info) {
  switch (info.kind) {
    case FieldKind::kBoolean: return "true | false";
    case FieldKind::kChoice: {
      std::string s;
      for (const std::string& c : info.choices) s += (s.empty() ? "" : " | ") + c;
      return s;
    }
    case FieldKind::kGrid: return "each whole in " + info.bounds.Text();
    case FieldKind::kInteger: return "whole, " + info.bounds.Text();
    case FieldKind::kNumber: return info.bounds.Text();
  }
  return "";
}

namespace internal {

YAML::Node ParseScalar(const std::string& text, const std::string& what) {
  // A command line's value is one word: read as a YAML scalar, never as a document (no lists, no maps).
  SEEKSIM_THROW_UNLESS(!text.empty(), what << " is empty");
  return YAML::Node(text);
}

void ThrowNotTunable(const std::string& name, const std::vector<std::string>& names) {
  SEEKSIM_THROW("--param " << name << ": not a tunable parameter (" << Join(names, ", ") << ")");
}

void ThrowUnknownField(const std::string& name) { SEEKSIM_THROW("'" << name << "' is not a field of this options table"); }

}  // namespace internal
}  // namespace seeksim::options
