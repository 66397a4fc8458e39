// What every verb shares: --noise takes every preset of sim::NoisePresets() (and a preset file) in
// every verb that has it, and refuses anything else naming the choices.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/sensor_noise.h"
#include "tests/support/cli_run.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::scenarios {
namespace {

using ::testing::HasSubstr;
using testing::CliRun;
using testing::Seeksim;

TEST(VerbTest, EveryNoisePresetWorksInEveryVerbThatTakesNoise) {
  const std::string preset = testing::TempFile("verb_test_preset.yaml", "color_sigma: 4\n");
  std::vector<std::string> noises = sim::SensorNoiseOptions::PresetNames();
  noises.push_back(preset);
  for (const std::string& n : noises) {
    const std::string out = ::testing::TempDir() + "/verb_test_render_" + std::to_string(n.size());
    CliRun r = Seeksim("render --scene baxter_drawer --width 64 --height 48 --noise " + n + " --out " + out);
    EXPECT_EQ(r.status, 0) << n << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr("noise " + n));
    r = Seeksim("detect --scene baxter_drawer --width 160 --height 120 --noise " + n);
    EXPECT_EQ(r.status, 0) << n << ": " << r.output;
    r = Seeksim("run drawer_detection --trials 1 --width 160 --height 120 --noise " + n);
    EXPECT_EQ(r.status, 0) << n << ": " << r.output;
  }
}

TEST(VerbTest, AnUnknownNoiseNamesTheChoices) {
  for (const std::string verb : {"render --scene baxter_drawer --out /tmp/x", "detect --scene baxter_drawer", "run drawer_detection"}) {
    const CliRun r = Seeksim(verb + " --noise kinect");
    EXPECT_NE(r.status, 0) << verb;
    EXPECT_THAT(r.output, HasSubstr("--noise kinect must be none, xtion, st_mc33 or a preset .yaml file")) << verb;
  }
}

}  // namespace
}  // namespace seeksim::scenarios
