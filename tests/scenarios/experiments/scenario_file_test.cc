// Scenario files of every kind: the shipped ones load; every bad field is an
// error naming the file, the field and the value.

#include "scenarios/experiments/scenario_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scenarios/experiments/detection_scenario.h"
#include "scenarios/experiments/green_box_scenario.h"
#include "scenarios/experiments/interaction_scenario.h"
#include "sim/check.h"

namespace seeksim::scenarios {
namespace {

using ::testing::HasSubstr;

TEST(ScenarioFileTest, EveryShippedScenarioLoadsWithItsKind) {
  int n = 0;
  for (const std::string& name : ShippedScenarios()) {
    const ScenarioFile f = OpenScenario(name);
    EXPECT_EQ(f.name, name);
    if (f.kind == "green_box") {
      EXPECT_NO_THROW(LoadGreenBoxScenario(name)) << name;
    } else if (f.kind == "detection") {
      EXPECT_NO_THROW(LoadDetectionScenario(name)) << name;
    } else {
      EXPECT_EQ(f.kind, "interaction") << name;
      EXPECT_NO_THROW(InteractionScenario::Load(name)) << name;
    }
    ++n;
  }
  EXPECT_GE(n, 13);
  EXPECT_GE(ShippedScenarios("green_box").size(), 6u);
  EXPECT_GE(ShippedScenarios("detection").size(), 2u);
}

TEST(ScenarioFileTest, ThePapersGridIsSixPositionsTimesThreeLuminosities) {
  const GreenBoxTrialOptions o = LoadGreenBoxScenario("green_box_paper_grid");
  EXPECT_EQ(o.positions.size(), 6u);
  EXPECT_EQ(o.luminosities.size(), 3u);
  EXPECT_EQ(o.trials, 18);
  EXPECT_NEAR(o.positions[1].z(), 30 * M_PI / 180, 1e-12);  // yaw in degrees in the file
  EXPECT_EQ(o.scenario, "green_box_paper_grid");
}

TEST(ScenarioFileTest, ThePapersOwnMethodRunsAlgorithmsOneAndTwoAsThePaperDoes) {
  const GreenBoxTrialOptions o = LoadGreenBoxScenario("st12_paper");
  EXPECT_EQ(o.detector, detector::fusion::DetectorProfile::kPaper);
  EXPECT_FALSE(o.search.found_at_max_depth);
  EXPECT_DOUBLE_EQ(o.search.best_found_min_prob, 0.0);
  EXPECT_FALSE(o.search.confirm_on_approach);
  EXPECT_FALSE(o.view.ordered_sensors);
  EXPECT_EQ(LoadGreenBoxScenario("st12_green_box").detector, detector::fusion::DetectorProfile::kSeeksim);
}

TEST(ScenarioFileTest, AWrongKindOrAnUnknownNameIsNamed) {
  try {
    LoadGreenBoxScenario("drawer_detection");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("field 'kind' = 'detection' must be 'green_box'"));
  }
  try {
    OpenScenario("no_such_scenario");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("neither a file nor a shipped scenario"));
    EXPECT_THAT(e.what(), HasSubstr("st12_green_box"));
  }
}

struct BadField {
  std::string yaml, message;
};

TEST(ScenarioFileTest, BadGreenBoxFieldsAreNamedWithTheirValue) {
  const std::string k = "kind: green_box\n";
  const std::vector<BadField> cases = {
      {k + "trials: 0\n", "field 'trials' = 0"},
      {k + "absent_rate: 1.5\n", "field 'absent_rate' = 1.5"},
      {k + "policy: spiral\n", "field 'policy' = 'spiral'"},
      {k + "camera: {width: 5}\n", "camera: field 'width' = 5"},
      {k + "camera: {sensor_noise: kinect}\n", "sensor_noise' = 'kinect'"},
      {k + "box: {positions: [[0.9, 0, 0]]}\n", "lies outside the 1.14 m workspace"},
      {k + "box: {positions: [[0.1, 0]]}\n", "positions[0]"},
      {k + "lighting: {luminosity: [0.5, 0.2]}\n", "luminosity"},
      {k + "lighting: {luminosities: [0.6, 9]}\n", "'luminosities'[1] = 9"},
      {k + "lighting: {luminosity: [0.5, 1], luminosities: [1]}\n", "not both"},
      {k + "clutter: maybe\n", "field 'clutter' = 'maybe' must be true or false"},
      {k + "lookalikes: {count: [1, 4]}\n", "field 'count' = [1, 4] must be whole numbers in [0, 3]"},
      {k + "lookalikes: {count: [0.5, 1]}\n", "must be whole numbers"},
      {k + "lookalikes: {kinds: [tin, vase]}\n", "field 'kinds' has 'vase'"},
      {k + "lookalikes: {count: [2, 2], kinds: [tin]}\n", "asks for up to 2 but 'kinds' names 1"},
      {k + "search: {initial_split: [2]}\n", "field 'initial_split' must be [rows, cols]"},
      {k + "search: {initial_split: [2, 0]}\n", "field 'initial_split' cols = 0 is outside [1, 8]"},
      {k + "search: {initial_split: [two, 3]}\n", "field 'initial_split' rows = 'two' is not a number"},
      {k + "search: {reject: all}\n", "field 'reject' = 'all' must be region or search"},
      {k + "search: {region_prior: flat}\n", "field 'region_prior' = 'flat' must be paper or fixed"},
      {k + "search: {found_at_max_depth: 3}\n", "field 'found_at_max_depth' = '3' must be true or false"},
      {k + "search: {best_found_min_prob: 1.2}\n", "field 'best_found_min_prob' = 1.2"},
      {k + "camera: {sensor: depth}\n", "field 'sensor' = 'depth' must be colour or rgbd"},
      {k + "search: {max_depth: 9}\n", "field 'max_depth' = 9"},
      {k + "search: {min_prob: 0.95, max_prob: 0.9}\n", "must be below max_prob"},
      {k + "search: {view_retries: -1}\n", "view_retries' = -1"},
      {k + "arm: {pose_error_mm: -2}\n", "pose_error_mm' = -2"},
      {k + "faults: {luminosity: 0.01}\n", "fault 'luminosity' = 0.01"},
      {k + "faults: {smoke: 1}\n", "unknown field 'smoke'"},
      {k + "faults: {dropped_frame: 0.1, dropped_frame: 0.2}\n", "appears twice"},
      {k + "lightning: {}\n", "unknown field 'lightning'"},
      {k + "detector: cnn\n", "field 'detector' = 'cnn' must be seeksim or paper"},
      {k + "search: {confirm_on_approach: 2}\n", "field 'confirm_on_approach' = '2' must be true or false"},
  };
  for (const BadField& c : cases) {
    try {
      GreenBoxScenarioFromYaml(YAML::Load(c.yaml), "bad.yaml");
      ADD_FAILURE() << "accepted:\n" << c.yaml;
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), HasSubstr("bad.yaml")) << c.yaml;
      EXPECT_THAT(e.what(), HasSubstr(c.message)) << c.yaml;
    }
  }
}

TEST(ScenarioFileTest, BadDetectionFieldsAreNamedWithTheirValue) {
  const std::string k = "kind: detection\n";
  const std::vector<BadField> cases = {
      {k, "field 'target' is missing"},
      {k + "target: toaster\n", "field 'target' = 'toaster'"},
      {k + "target: handle_drawer\nviews: 0\n", "field 'views' = 0"},
      {k + "target: handle_drawer\nwidth: 4000\n", "field 'width' = 4000"},
      {k + "target: handle_drawer\nfaults: {depth_dropout: 2}\n", "fault 'depth_dropout' = 2"},
  };
  for (const BadField& c : cases) {
    try {
      DetectionScenarioFromYaml(YAML::Load(c.yaml), "bad.yaml");
      ADD_FAILURE() << "accepted:\n" << c.yaml;
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), HasSubstr(c.message)) << c.yaml;
    }
  }
}

}  // namespace
}  // namespace seeksim::scenarios
