#include "scenarios/datasets/worker_processes.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace seeksim::scenarios {
namespace {

namespace fs = std::filesystem;

std::vector<pid_t> ChildrenOf(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  std::vector<pid_t> children;
  for (pid_t c; in >> c;) children.push_back(c);
  return children;
}

bool Alive(pid_t pid) {
  // A zombie has ended: only its parent's wait is missing.
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const size_t paren = line.rfind(')');
  return paren != std::string::npos && paren + 2 < line.size() && line[paren + 2] != 'Z';
}

// `kill -9` of a sweep leaves no worker running, and the next sweep removes the scratch folder it left.
TEST(WorkerProcessesTest, WorkersDieWithTheirParentAndItsScratchIsRemovedNextTime) {
  std::vector<std::string> args = {SEEKSIM_CLI, "tune", "--scenario", "drawer_detection", "--trials", "400", "--workers", "2",
                                   "--param", "front.size.width[0]=0.1,0.15,0.2,0.25", "--out", ::testing::TempDir() + "/workers_tune"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t parent = 0;
  ASSERT_EQ(posix_spawn(&parent, SEEKSIM_CLI, &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  std::vector<pid_t> workers;
  for (int i = 0; i < 600 && workers.size() < 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    workers = ChildrenOf(parent);
  }
  ASSERT_EQ(workers.size(), 2u) << "the sweep started no workers";
  const fs::path scratch = fs::temp_directory_path() / ("seeksim_tune_" + std::to_string(parent));
  EXPECT_TRUE(fs::is_directory(scratch));
  ::kill(parent, SIGKILL);
  ::waitpid(parent, nullptr, 0);
  bool any = true;
  for (int i = 0; i < 100 && any; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    any = Alive(workers[0]) || Alive(workers[1]);
  }
  EXPECT_FALSE(any) << "a worker outlived its parent";
  // The scratch folder of the dead sweep is removed when the next one starts.
  const std::string mine = ScratchDirectory("seeksim_tune_");
  EXPECT_FALSE(fs::exists(scratch));
  EXPECT_TRUE(fs::is_directory(mine));
  fs::remove_all(mine);
}

}  // namespace
}  // namespace seeksim::scenarios
