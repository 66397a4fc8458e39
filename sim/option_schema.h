#pragma once
// One table per options struct: each setting's name (its YAML key), command-line
// flag, tune names, bounds, default and one line of doc, written once. The table
// reads a setting from a scenario file's section and from a command line's value
// with the same checks and messages, sets it from a tuning grid's number,
// validates a whole struct, and writes the field table of the docs, so no
// setting is spelled a second time anywhere.
//
//   const options::Schema<SearchOptions>& s = SearchOptionsSchema();
//   s.Read(yaml_section, options, "st12.yaml: search");   // the scenario file
//   s.Set(options, "max_depth", "4", "--max-depth");       // the command line
//   s.Tune(options, "MAXDEPTH", 4);                        // a tuning grid's point
//   s.Validate(options, "search");                         // every field in its bounds

#include <yaml-cpp/yaml.h>

#include <functional>
#include <type_traits>
#include <string>
#include <vector>

#include "sim/yaml_fields.h"

namespace seeksim::options {

enum class FieldKind {
  kInteger,  // a whole number
  kNumber,   // a finite number
  kBoolean,  // true | false
  kChoice,   // one of `choices` (an enum, in the enum's order)
  kGrid,     // [rows, cols] in YAML, ROWSxCOLS on a command line: two whole numbers
};

// An interval of allowed numbers; each end may be open.
struct Bounds {
  double lo = 0, hi = 0;
  bool lo_open = false, hi_open = false;
  bool Contains(double v) const;
  std::string Text() const;  // "[1, 6]", "(0, 1]"
};

// What the table says of one setting, whatever the struct.
struct FieldInfo {
  std::string name;                  // snake_case: the YAML key and the name in code and JSON
  std::string flag;                  // "--max-depth"; empty: not on the command line
  std::vector<std::string> tune;     // the names a tuning grid may give it (kGrid: one per number); empty: not tunable
  FieldKind kind = FieldKind::kNumber;
  Bounds bounds;                     // of the number (kGrid: of each; kBoolean, kChoice: unused)
  std::vector<std::string> choices;  // kChoice: the spellings
  std::string doc;                   // one line

  FieldInfo& Tunable(std::vector<std::string> names) { tune = std::move(names); return *this; }
  FieldInfo& In(Bounds allowed) { bounds = allowed; return *this; }
  FieldInfo& OneOf(std::vector<std::string> spellings) { choices = std::move(spellings); return *this; }
};
// A field's name, flag and doc; Tunable, In and OneOf add the rest: Info(...).Tunable({...}).In({1, 6}).
inline FieldInfo Info(std::string name, std::string flag, std::string doc) {
  FieldInfo info;
  info.name = std::move(name);
  info.flag = std::move(flag);
  info.doc = std::move(doc);
  return info;
}

// The value of a setting as numbers: one (a kChoice's index, a kBoolean's 0 or 1) or two (kGrid).
using Value = std::vector<double>;

// Reads `node` as `info`'s value and checks its bounds; throws seeksim::Error naming `what` (the
// file and field, or the flag) and the value. A kGrid takes [rows, cols] or "ROWSxCOLS".
Value ReadValue(const FieldInfo& info, const YAML::Node& node, const std::string& what);
// Throws naming `what` unless `v` may be one number of `info`'s value (in its bounds, whole where it
// must be, a choice's index).
void CheckNumber(const FieldInfo& info, double v, const std::string& what);
// Throws naming `what` unless `value` is one of `info`'s values.
void CheckValue(const FieldInfo& info, const Value& value, const std::string& what);
// The value as a scenario file writes it: 3, 0.9, true, paper, [2, 3].
std::string ShowValue(const FieldInfo& info, const Value& value);
// The allowed values as the docs show them: [1, 6], true | false, paper | fixed.
std::string ShowAllowed(const FieldInfo& info);

namespace internal {
YAML::Node ParseScalar(const std::string& text, const std::string& what);
[[noreturn]] void ThrowNotTunable(const std::string& name, const std::vector<std::string>& names);
[[noreturn]] void ThrowUnknownField(const std::string& name);
}  // namespace internal

template <class Options>
struct Field {
  FieldInfo info;
  std::function<Value(const Options&)> get;
  std::function<void(Options&, const Value&)> set;
};

template <class Options>
class Schema {
 public:
  explicit Schema(std::vector<Field<Options>> fields) : fields_(std::move(fields)) {}

  const std::vector<Field<Options>>& fields() const { return fields_; }
  // What the table says of each field, in order.
  std::vector<FieldInfo> Infos() const {
    std::vector<FieldInfo> infos;
    for (const Field<Options>& f : fields_) infos.push_back(f.info);
    return infos;
  }
  // The field named `name`, or null.
  const Field<Options>* Find(const std::string& name) const {
    for (const Field<Options>& f : fields_) {
      if (f.info.name == name) return &f;
    }
    return nullptr;
  }

  // Every key of the YAML map `map` that names a field into `options`; a key that is neither a field
  // nor one of `extra` (read by the caller) is an error naming `where`.
  void Read(const YAML::Node& map, Options& options, const std::string& where, const std::vector<std::string>& extra = {}) const {
    std::vector<std::string> keys = extra;
    for (const Field<Options>& f : fields_) keys.push_back(f.info.name);
    yaml::CheckKeys(map, keys, where);
    for (const Field<Options>& f : fields_) {
      if (const YAML::Node n = map[f.info.name]) f.set(options, ReadValue(f.info, n, where + ": field '" + f.info.name + "'"));
    }
  }
  // The field `name` from `text` (a command line's value, read as YAML), naming `what` (its flag).
  void Set(Options& options, const std::string& name, const std::string& text, const std::string& what) const {
    const Field<Options>& f = Get(name);
    f.set(options, ReadValue(f.info, internal::ParseScalar(text, what), what));
  }
  // The field a tuning grid calls `tune_name` set to `v` (kGrid: the one number of it that name is).
  void Tune(Options& options, const std::string& tune_name, double v) const {
    for (const Field<Options>& f : fields_) {
      for (size_t k = 0; k < f.info.tune.size(); ++k) {
        if (f.info.tune[k] != tune_name) continue;
        CheckNumber(f.info, v, "--param " + tune_name);
        Value value = f.get(options);
        value[f.info.kind == FieldKind::kGrid ? k : 0] = v;
        f.set(options, value);
        return;
      }
    }
    internal::ThrowNotTunable(tune_name, TuneNames());
  }
  // The schema name of the field a tuning grid calls `tune_name` (MAXDEPTH -> max_depth; a grid's
  // rows -> initial_rows: each number of a kGrid is a parameter of its own), or empty.
  std::string TuneField(const std::string& tune_name) const {
    for (const Field<Options>& f : fields_) {
      for (size_t k = 0; k < f.info.tune.size(); ++k) {
        if (f.info.tune[k] == tune_name) return f.info.kind == FieldKind::kGrid ? f.info.tune[k] : f.info.name;
      }
    }
    return "";
  }
  // Every tune name, in table order.
  std::vector<std::string> TuneNames() const {
    std::vector<std::string> names;
    for (const Field<Options>& f : fields_) names.insert(names.end(), f.info.tune.begin(), f.info.tune.end());
    return names;
  }
  // Throws naming `where`, the field and the value of the first field outside its bounds.
  void Validate(const Options& options, const std::string& where) const {
    for (const Field<Options>& f : fields_) CheckValue(f.info, f.get(options), where + "." + f.info.name);
  }
  // The docs' table of the fields: name, flag, tune names, allowed values, the default in `defaults`, doc.
  std::string MarkdownTable(const Options& defaults) const {
    // A cell's own '|' is escaped.
    auto cell = [](std::string s) {
      for (size_t i = s.find('|'); i != std::string::npos; i = s.find('|', i + 2)) s.insert(i, "\\");
      return s;
    };
    std::string table = "| field | flag | tune | allowed | default | meaning |\n|---|---|---|---|---|---|\n";
    for (const Field<Options>& f : fields_) {
      std::string tune;
      for (const std::string& t : f.info.tune) tune += (tune.empty() ? "`" : ", `") + t + "`";
      table += "| `" + f.info.name + "` | " + (f.info.flag.empty() ? "" : "`" + f.info.flag + "`") + " | " + tune + " | " +
               cell(ShowAllowed(f.info)) + " | `" + ShowValue(f.info, f.get(defaults)) + "` | " + cell(f.info.doc) + " |\n";
    }
    return table;
  }

 private:
  const Field<Options>& Get(const std::string& name) const {
    const Field<Options>* f = Find(name);
    if (!f) internal::ThrowUnknownField(name);
    return *f;
  }

  std::vector<Field<Options>> fields_;
};

// Fields of the usual types. `access` is a member pointer (&Options::max_depth) or a callable that
// gives the member's reference ([](Options& o) -> int& { return o.view.width; }).
namespace internal {
template <class O, class Access>
decltype(auto) Member(Access access, O& o) {
  return std::invoke(access, o);
}
template <class O, class Access>
decltype(auto) ReadMember(Access access, const O& o) {
  return std::invoke(access, const_cast<O&>(o));  // read only
}
}  // namespace internal

template <class O, class Access>
Field<O> IntegerField(FieldInfo info, Access access) {
  info.kind = FieldKind::kInteger;
  return {std::move(info), [access](const O& o) { return Value{static_cast<double>(internal::ReadMember(access, o))}; },
          [access](O& o, const Value& v) {
            auto& m = internal::Member(access, o);
            m = static_cast<std::remove_reference_t<decltype(m)>>(v[0]);
          }};
}
template <class O, class Access>
Field<O> NumberField(FieldInfo info, Access access) {
  info.kind = FieldKind::kNumber;
  return {std::move(info), [access](const O& o) { return Value{internal::ReadMember(access, o)}; },
          [access](O& o, const Value& v) { internal::Member(access, o) = v[0]; }};
}
// A number given in other units than it is kept in: kept = to_kept(given), given = to_given(kept)
// (mm kept in m: v / 1000 and v * 1000).
template <class O, class Access>
Field<O> ConvertedNumberField(FieldInfo info, Access access, double (*to_kept)(double), double (*to_given)(double)) {
  info.kind = FieldKind::kNumber;
  return {std::move(info), [access, to_given](const O& o) { return Value{to_given(internal::ReadMember(access, o))}; },
          [access, to_kept](O& o, const Value& v) { internal::Member(access, o) = to_kept(v[0]); }};
}
template <class O, class Access>
Field<O> BooleanField(FieldInfo info, Access access) {
  info.kind = FieldKind::kBoolean;
  return {std::move(info), [access](const O& o) { return Value{internal::ReadMember(access, o) ? 1.0 : 0.0}; },
          [access](O& o, const Value& v) { internal::Member(access, o) = v[0] != 0; }};
}
// An enum whose values are 0, 1, ... in the order of `info.choices`.
template <class O, class Access>
Field<O> ChoiceField(FieldInfo info, Access access) {
  info.kind = FieldKind::kChoice;
  return {std::move(info), [access](const O& o) { return Value{static_cast<double>(static_cast<int>(internal::ReadMember(access, o)))}; },
          [access](O& o, const Value& v) {
            auto& m = internal::Member(access, o);
            m = static_cast<std::remove_reference_t<decltype(m)>>(static_cast<int>(v[0]));
          }};
}
template <class O>
Field<O> GridField(FieldInfo info, int O::*rows, int O::*cols) {
  info.kind = FieldKind::kGrid;
  return {std::move(info), [rows, cols](const O& o) { return Value{static_cast<double>(o.*rows), static_cast<double>(o.*cols)}; },
          [rows, cols](O& o, const Value& v) {
            o.*rows = static_cast<int>(v[0]);
            o.*cols = static_cast<int>(v[1]);
          }};
}

}  // namespace seeksim::options
