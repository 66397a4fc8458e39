#include "scenarios/experiments/build_info.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/support/cli_run.h"

namespace seeksim::scenarios {
namespace {

// The revision every JSON output carries is the checkout's when this build ran (it used to be the
// one of the last CMake configure, however many commits before).
TEST(BuildInfoTest, TheRevisionIsTheCheckoutsAtThisBuild) {
  const testing::CliRun git =
      testing::RunCommand(std::string("git -C '") + SEEKSIM_SOURCE_DIR + "' rev-parse --short=12 HEAD 2>/dev/null");
  std::string head = git.status == 0 ? git.output : "";
  while (!head.empty() && (head.back() == '\n' || head.back() == '\r')) head.pop_back();
  if (head.empty()) GTEST_SKIP() << SEEKSIM_SOURCE_DIR << " is not a git checkout (or git is missing)";
  const std::string revision = kGitRevision;
  EXPECT_TRUE(revision == head || revision == head + "-dirty") << revision << " against HEAD " << head;
}

}  // namespace
}  // namespace seeksim::scenarios
