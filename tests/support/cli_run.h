#pragma once
// Running the seeksim binary from a test: its exit status and its output (stdout and stderr together).
// SEEKSIM_CLI is the binary's path, defined for every test target (tests/CMakeLists.txt).

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

extern char** environ;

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

// Starts seeksim with `args` (without the program), its output discarded, and returns its pid
// (0 if it could not start) for the test to wait for or kill.
inline pid_t SpawnSeeksim(std::vector<std::string> args) {
  args.insert(args.begin(), SEEKSIM_CLI);
  std::vector<char*> argv;
  for (std::string& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  if (posix_spawn(&pid, SEEKSIM_CLI, &actions, nullptr, argv.data(), environ) != 0) pid = 0;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

}  // namespace seeksim::testing
