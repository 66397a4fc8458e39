// Every input a fuzz target ever crashed on (tests/fuzz/regressions/<target>/), and the seed corpora,
// through the same loader functions in the ordinary build: each must load or be rejected with
// seeksim::Error.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/fuzz/fuzz_targets.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::fuzz {
namespace {

std::string Read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class FuzzRegressionTest : public testing::MujocoTest {};

TEST_F(FuzzRegressionTest, EveryFoundCrashAndSeedIsLoadedOrCleanlyRejected) {
  const std::filesystem::path root = std::filesystem::path(SEEKSIM_SOURCE_DIR) / "tests/fuzz";
  int regressions = 0, seeds = 0;
  for (const Target& t : Targets()) {
    for (const char* kind : {"regressions", "corpus"}) {
      const std::filesystem::path dir = root / kind / t.name;
      if (!std::filesystem::is_directory(dir)) continue;
      for (const auto& e : std::filesystem::directory_iterator(dir)) {
        SCOPED_TRACE(e.path().string());
        EXPECT_NO_THROW(t.run(Read(e.path())));
        (std::string(kind) == "regressions" ? regressions : seeds) += 1;
      }
    }
  }
  EXPECT_GE(seeds, 6);
  EXPECT_GE(regressions, 4);  // the crashes the first fuzz runs found (tests/fuzz/regressions/README.md)
}

}  // namespace
}  // namespace seeksim::fuzz
