#include "scenarios/experiments/interaction_scenario.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scenarios/experiments/scenario_file.h"
#include "sim/check.h"

namespace seeksim::scenarios {
namespace {

const char* kMinimal = R"(kind: interaction
objects: {static: [table, microwave], tabletop: [mug]}
areas: [{object: microwave, verb: heat}]
hand:
  keyframes: [{t: 0, point_at: mug}]
expect: {command: "<heat the mug>"}
)";

// The error message of loading `yaml` with `line` appended at the top level ("" when it loads).
std::string ErrorOf(const std::string& yaml) {
  try {
    InteractionScenario::FromYaml(YAML::Load(yaml), "test.yaml");
    return "";
  } catch (const Error& e) {
    return e.what();
  }
}

TEST(InteractionScenarioTest, EveryShippedScenarioLoads) {
  int n = 0;
  for (const std::string& name : ShippedScenarios("interaction")) {
    const InteractionScenario s = InteractionScenario::Load(name);
    EXPECT_EQ(s.name, name);
    EXPECT_FALSE(s.tabletop_objects.empty());
    ++n;
  }
  EXPECT_GE(n, 4);
}

TEST(InteractionScenarioTest, DefaultsFillWhatAMinimalFileLeavesOut) {
  const InteractionScenario s = InteractionScenario::FromYaml(YAML::Load(kMinimal), "test.yaml");
  EXPECT_EQ(s.scene, "baxter_pointing");
  EXPECT_EQ(s.width, 640);
  EXPECT_DOUBLE_EQ(s.frame_rate_hz, 15);
  EXPECT_DOUBLE_EQ(s.interaction.select_s, 1.0);
  EXPECT_FALSE(s.camera_eye_B.has_value());
  EXPECT_EQ(s.expected_command, "<heat the mug>");
  EXPECT_NO_THROW(s.interaction.Validate());
}

TEST(InteractionScenarioTest, EachBadFieldIsNamedWithItsValue) {
  const std::string m = kMinimal;
  const struct {
    std::string yaml, expected;
  } cases[] = {
      {m + "frame_rate_hz: 0\n", "frame_rate_hz' = 0 is outside [1, 120]"},
      {m + "width: 640.5\n", "width' = 640.5 is not a whole number"},
      {m + "sensor_noise: kinect\n", "sensor_noise' = 'kinect'"},
      {m + "world_model: oracle\n", "world_model' = 'oracle'"},
      {m + "colour: red\n", "unknown field 'colour'"},
      {m + "table: shelf\n", "table' = 'shelf' is not one of objects.static"},
      {m + "camera: {eye: [0, 0, 1]}\n", "camera: field 'look_at' is missing"},
      {m + "camera: {eye: [0, 0], look_at: [1, 0, 0]}\n", "field 'eye' must be [x, y, z]"},
      {m + "camera: {eye: [1, 0, .nan], look_at: [1, 0, 0]}\n", "is not finite"},
      {m + "interaction: {select_s: -1}\n", "interaction: field 'select_s' = -1"},
      {m + "interaction: {max_ray_distance: fast}\n", "max_ray_distance' = 'fast' is not a number"},
      {"kind: search\n", "kind' = 'search' must be 'interaction'"},
      {"kind: interaction\nhand: {keyframes: [{t: 0}]}\n", "field 'objects' is missing"},
      {"kind: interaction\nobjects: {static: [table]}\nhand: {keyframes: [{t: 0}]}\n", "objects.tabletop must name"},
      {"kind: interaction\nobjects: {static: [table], tabletop: [mug, mug]}\nhand: {keyframes: [{t: 0}]}\n", "'mug' is listed twice"},
      {"kind: interaction\nobjects: {static: [table], tabletop: [mug]}\nareas: [{object: fridge, verb: chill}]\nhand: {keyframes: [{t: 0}]}\n",
       "areas[0]: field 'object' = 'fridge'"},
      {"kind: interaction\nobjects: {static: [table], tabletop: [mug]}\nhand: {keyframes: []}\n", "hand.keyframes must be a non-empty list"},
      {"kind: interaction\nobjects: {static: [table], tabletop: [mug]}\nhand: {jitter: {position_m: 0.5}, keyframes: [{t: 0}]}\n",
       "position_m' = 0.5 is outside"},
      {m + "seed: 1\nseed: 2\n", "field 'seed' appears twice"},
      {m + "perception: {front_depths: {microwave: 3}}\n", "front_depths: field 'microwave' = 3 is outside [0.05, 2]"},
      {m + "perception: {front_depths: {[a]: 0.3}}\n", "field 'front_depths' has a key that is not an object's name"},
      {m + "perception: {front_depths: [0.3]}\n", "field 'front_depths' must be a map of object to depth"},
      {m + "perception: {microwave_depth: 0.3}\n", "unknown field 'microwave_depth'"},
  };
  for (const auto& c : cases) {
    const std::string error = ErrorOf(c.yaml);
    EXPECT_NE(error.find(c.expected), std::string::npos) << "yaml:\n" << c.yaml << "\nerror: " << error;
    EXPECT_NE(error.find("test.yaml"), std::string::npos) << error;
  }
}

TEST(InteractionScenarioTest, MissingAndMalformedFilesAreNamed) {
  try {
    InteractionScenario::Load("no_such_scenario");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("pointing_heat_mug"), std::string::npos) << e.what();  // lists the shipped ones
  }
  const std::string path = ::testing::TempDir() + "/broken.yaml";
  std::ofstream(path) << "kind: interaction\nobjects: {static: [table\n";
  try {
    InteractionScenario::Load(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace seeksim::scenarios
