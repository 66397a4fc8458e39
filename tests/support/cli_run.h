#pragma once
// Running the seeksim binary from a test: its exit status and its output (stdout and stderr together).
// SEEKSIM_CLI is the binary's path, defined for every test target (tests/CMakeLists.txt).

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace seeksim::testing {

struct CliRun {
  int status = -1;
  std::string output;  // stdout and stderr together
};

// A shell command's exit status and its standard output (add 2>&1 for stderr too).
inline CliRun RunCommand(const std::string& command) {
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.output.append(buffer.data(), n);
  const int raw = pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return run;
}

// `env` (e.g. "SEEKSIM_GL=egl") is put before the command.
inline CliRun Seeksim(const std::string& args, const std::string& env = "") {
  return RunCommand(env + (env.empty() ? "" : " ") + SEEKSIM_CLI + " " + args + " 2>&1");
}

// Writes `text` to TempDir()/name and returns the path. The file appears whole (written beside it,
// then renamed): ctest runs tests in parallel processes whose fixtures write the same files.
inline std::string TempFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  const std::string tmp = path + ".tmp" + std::to_string(getpid());
  std::ofstream(tmp) << text;
  std::rename(tmp.c_str(), path.c_str());
  return path;
}

}  // namespace seeksim::testing
