#include "scenarios/datasets/worker_processes.h"

#include "tests/support/cli_run.h"

#include <signal.h>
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
  const pid_t parent = testing::SpawnSeeksim({"tune", "--scenario", "drawer_detection", "--trials", "400", "--workers", "2",
                                   "--param", "front.size.width[0]=0.1,0.15,0.2,0.25", "--out", ::testing::TempDir() + "/workers_tune"});
  ASSERT_GT(parent, 0) << "seeksim did not start";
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
