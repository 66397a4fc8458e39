#include "scenarios/cli/verb.h"

#include <filesystem>

#include "sim/frame_io.h"

namespace seeksim::scenarios::cli {

CLI::Option* AddJsonOption(CLI::App& command, std::string& path, const std::string& what) {
  return command.add_option("--json", path, what);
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
