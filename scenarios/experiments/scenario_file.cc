#include "scenarios/experiments/scenario_file.h"

#include <cstdlib>
#include <filesystem>
#include <set>

#include "sim/check.h"
#include "sim/yaml_fields.h"

namespace seeksim::scenarios {
namespace fs = std::filesystem;

std::string ScenarioDirectory() {
  const char* env = std::getenv("SEEKSIM_SCENARIOS_DIR");
  return (env && *env) ? env : SEEKSIM_SCENARIOS_DIR;
}

std::vector<std::string> ShippedScenarios(const std::string& kind) {
  std::set<std::string> names;
  std::error_code ec;
  if (!fs::is_directory(ScenarioDirectory(), ec)) return {};
  for (const auto& e : fs::directory_iterator(ScenarioDirectory())) {
    if (e.path().extension() != ".yaml") continue;
    if (!kind.empty()) {
      try {
        const YAML::Node root = YAML::LoadFile(e.path().string());
        if (!root.IsMap() || !root["kind"] || root["kind"].as<std::string>() != kind) continue;
      } catch (const YAML::Exception&) {
        continue;
      }
    }
    names.insert(e.path().stem().string());
  }
  return {names.begin(), names.end()};
}

ScenarioFile OpenScenario(const std::string& name_or_path) {
  SEEKSIM_THROW_UNLESS(!name_or_path.empty(), "scenario: no name or file given");
  const fs::path shipped = fs::path(ScenarioDirectory()) / (name_or_path + ".yaml");
  std::error_code ec;
  const std::string file = fs::is_regular_file(name_or_path, ec) ? name_or_path
                           : fs::is_regular_file(shipped, ec)    ? shipped.string()
                                                                 : "";
  if (file.empty()) {
    std::string known;
    for (const std::string& n : ShippedScenarios()) known += (known.empty() ? "" : ", ") + n;
    SEEKSIM_NOT_FOUND_UNLESS(false, "scenario '" << name_or_path << "' is neither a file nor a shipped scenario (shipped: " << known << ")");
  }
  ScenarioFile s;
  s.file = file;
  s.name = fs::path(file).stem().string();
  s.root = yaml::LoadFile(file);
  SEEKSIM_THROW_UNLESS(s.root.IsMap(), file << ": a scenario must be a YAML map");
  try {
    s.kind = yaml::String(s.root, "kind", file);
  } catch (const YAML::Exception& e) {
    SEEKSIM_THROW(file << ": malformed field 'kind' (line " << e.mark.line + 1 << "): " << e.msg);
  }
  return s;
}

ScenarioFile OpenScenario(const std::string& name_or_path, const std::string& kind) {
  ScenarioFile s = OpenScenario(name_or_path);
  SEEKSIM_THROW_UNLESS(s.kind == kind, s.file << ": field 'kind' = '" << s.kind << "' must be '" << kind << "' here");
  return s;
}

void ThrowMalformedScenario(const std::string& file, const YAML::Exception& e) {
  SEEKSIM_THROW(file << ": malformed scenario (line " << e.mark.line + 1 << "): " << e.msg);
}

}  // namespace seeksim::scenarios
