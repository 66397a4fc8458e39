#include "scenarios/cli/verb.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>

#include "sim/check.h"
#include "sim/sensor_noise.h"
#include "sim/files.h"

namespace seeksim::scenarios::cli {

CLI::Option* AddJsonOption(CLI::App& command, std::string& path, const std::string& what) {
  // Refused before any work is done: a directory cannot become the JSON file.
  return command.add_option("--json", path, what)->check([](const std::string& p) {
    return std::filesystem::is_directory(p) ? "--json " + p + " is a directory; give a file name" : std::string();
  });
}

CLI::Option* AddNoiseOption(CLI::App& command, std::string& noise, const std::string& what) {
  std::string presets;
  for (const sim::NoisePreset& p : sim::NoisePresets()) presets += (presets.empty() ? "" : " | ") + p.name;
  return command.add_option("--noise", noise, what + ": " + presets + " | a preset .yaml file (seeksim fit-noise --out)")
      ->check([](const std::string& n) {
        if (sim::SensorNoiseOptions::IsPresetName(n) || sim::SensorNoiseOptions::IsPresetFile(n)) return std::string();
        return "--noise " + n + " must be " + sim::SensorNoiseOptions::PresetChoices();
      });
}

CLI::Validator WholeIn(long long lo, long long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) {
        long long v = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (error == std::errc() && end == text.data() + text.size() && v >= lo && v <= hi) return std::string();
        return text + " must be a whole number in " + range;
      },
      "INT in " + range);
}

CLI::Validator NumberIn(double lo, double hi) {
  const std::string range = "[" + ExactNumber(lo) + ", " + ExactNumber(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (!text.empty() && end == text.c_str() + text.size() && v >= lo && v <= hi) return std::string();
        return text + " must be a number in " + range;
      },
      "NUMBER in " + range);
}

CLI::Validator Positive() {
  return CLI::Validator(
      [](std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (!text.empty() && end == text.c_str() + text.size() && v > 0) return std::string();
        return text + " must be a number > 0";
      },
      "NUMBER > 0");
}

namespace {

void CheckNumber(const CLI::Option& option, const std::string& value) {
  const std::string type = option.get_type_name();
  const std::string name = option.get_name();
  if (type.starts_with("FLOAT")) {
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    SEEKSIM_THROW_UNLESS(std::isfinite(v), name << " = " << value << " is not a finite number");
  } else if (type.starts_with("UINT")) {
    std::uint64_t v = 0;
    const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), v);
    SEEKSIM_THROW_UNLESS(error == std::errc() && end == value.data() + value.size(),
                         name << " = " << value << " must be a whole number in [0, 18446744073709551615]");
  }
}

}  // namespace

void CheckParsedNumbers(const CLI::App& app) {
  for (const CLI::Option* option : app.get_options()) {
    for (const std::string& value : option->results()) CheckNumber(*option, value);
  }
  for (const CLI::App* sub : app.get_subcommands()) CheckParsedNumbers(*sub);
}

void WriteJsonFile(const nlohmann::json& json, const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  sim::WriteTextAtomically(json.dump(2) + "\n", path);
}

void PrintAndWrite(const std::string& table, const nlohmann::json& json, const std::string& json_path, std::ostream& out) {
  out << table;
  if (json_path.empty()) return;
  WriteJsonFile(json, json_path);
  out << "wrote " << json_path << "\n";
}

}  // namespace seeksim::scenarios::cli
