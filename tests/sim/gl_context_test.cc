#include "sim/gl_context.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>

#include "sim/check.h"

namespace seeksim::sim {
namespace {

TEST(GlContextTest, ParsesBackendNamesAndRejectsOthers) {
  EXPECT_EQ(ParseGlBackend("osmesa"), GlBackend::kOsmesa);
  EXPECT_EQ(ParseGlBackend("egl"), GlBackend::kEgl);
  try {
    ParseGlBackend("glx");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("SEEKSIM_GL='glx' is not a GL backend (use osmesa or egl)"));
  }
  EXPECT_EQ(GlBackendName(GlBackend::kEgl), "egl");
}

TEST(GlContextTest, EnvironmentSelectsTheBackend) {
  setenv("SEEKSIM_GL", "egl", 1);
  EXPECT_EQ(GlBackendFromEnvironment(), GlBackend::kEgl);
  setenv("SEEKSIM_GL", "", 1);
  EXPECT_EQ(GlBackendFromEnvironment(), GlBackend::kOsmesa);
  unsetenv("SEEKSIM_GL");
  EXPECT_EQ(GlBackendFromEnvironment(), GlBackend::kOsmesa);
  setenv("SEEKSIM_GL", "directx", 1);
  EXPECT_THROW(GlBackendFromEnvironment(), Error);
  unsetenv("SEEKSIM_GL");
}

TEST(GlContextTest, SharedContextReportsItsRenderer) {
  GlContext& context = SharedGlContext();
  EXPECT_EQ(context.backend(), GlBackend::kOsmesa);
  // A real GL implementation answers, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), GL 4.5 ...".
  EXPECT_THAT(context.renderer_string(), ::testing::HasSubstr(", GL "));
  EXPECT_EQ(&SharedGlContext(), &context);  // made once, reused
}

}  // namespace
}  // namespace seeksim::sim
