#include "scenarios/experiments/build_info.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace seeksim::scenarios {
namespace {

// The revision every JSON output carries is the checkout's when this build ran (it used to be the
// one of the last CMake configure, however many commits before).
TEST(BuildInfoTest, TheRevisionIsTheCheckoutsAtThisBuild) {
  const std::string command = std::string("git -C '") + SEEKSIM_SOURCE_DIR + "' rev-parse --short=12 HEAD 2>/dev/null";
  std::string head;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char line[64] = {};
    if (std::fgets(line, sizeof line, pipe)) head = line;
    pclose(pipe);
  }
  while (!head.empty() && (head.back() == '\n' || head.back() == '\r')) head.pop_back();
  if (head.empty()) GTEST_SKIP() << SEEKSIM_SOURCE_DIR << " is not a git checkout (or git is missing)";
  const std::string revision = kGitRevision;
  EXPECT_TRUE(revision == head || revision == head + "-dirty") << revision << " against HEAD " << head;
}

}  // namespace
}  // namespace seeksim::scenarios
