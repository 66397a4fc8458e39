#pragma once
// The real RGB-D frames of ../shared/real/ beside the repository (its README lists them). They are not
// part of the repository: a test that reads them skips, saying so, where the folder is absent.

#include <filesystem>
#include <string>

namespace seeksim::testing {

// The folder, or "" when it is absent.
inline std::string RealFramesDir() {
  const std::filesystem::path dir = std::filesystem::path(SEEKSIM_SOURCE_DIR) / ".." / "shared" / "real";
  return std::filesystem::is_directory(dir) ? std::filesystem::canonical(dir).string() : "";
}

}  // namespace seeksim::testing

// In a test body: the real frames' folder as `dir`, or a skip with the reason.
#define SEEKSIM_REAL_FRAMES_OR_SKIP(dir)                                                               \
  const std::string dir = ::seeksim::testing::RealFramesDir();                                         \
  if (dir.empty()) GTEST_SKIP() << "../shared/real/ is absent: the real-frame checks need its frames"
