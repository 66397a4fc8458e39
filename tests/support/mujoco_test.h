#pragma once
// Test support: a fixture that fails the test on any MuJoCo warning or error
// (MuJoCo's user handlers are redirected for the test's duration), and small
// helpers shared by the suites.

#include <gtest/gtest.h>

#include <string>

namespace seeksim::testing {

class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
};

// A minimal MJCF scene: a light, a floor plane at z = 0, offscreen 1280x960,
// near plane 0.02 m, with `body` XML inserted into the worldbody.
std::string SceneXml(const std::string& body);

// Path of a shipped scene file (models/scenes/NAME.xml).
std::string ScenePath(const std::string& name);

}  // namespace seeksim::testing
