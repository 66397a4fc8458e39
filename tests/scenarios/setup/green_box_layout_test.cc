#include "scenarios/setup/green_box_layout.h"

#include <gtest/gtest.h>

#include <fstream>

#include "sim/check.h"
#include "tests/support/error_of.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::scenarios {
namespace {

class GreenBoxLayoutTest : public testing::MujocoTest {};

TEST(LightColourTest, IsWhiteAt6500KWarmBelowAndColdAboveAtOneLuminance) {
  EXPECT_LT((LightColour(6500) - Eigen::Vector3d::Ones()).norm(), 1e-9);
  for (double k : {2000.0, 3000.0, 4500.0, 8000.0, 10000.0}) {
    const Eigen::Vector3d c = LightColour(k);
    EXPECT_NEAR(0.299 * c.x() + 0.587 * c.y() + 0.114 * c.z(), 1.0, 1e-9) << k;
  }
  EXPECT_GT(LightColour(3000).x(), LightColour(3000).z() * 2);
  EXPECT_GT(LightColour(9000).z(), LightColour(9000).x());
  EXPECT_GT(LightColour(2500).x() / LightColour(2500).z(), LightColour(4000).x() / LightColour(4000).z());  // warmer is redder
}

// The colour temperature, lamps, sun and glossy box a world draws reach the model, the green things
// are placed, and laying out a trial without them restores the scene as modelled.
TEST_F(GreenBoxLayoutTest, AWorldsDrawsReachTheSceneAndAreUndoneByTheNextLayout) {
  GreenBoxScene scene = GreenBoxScene::Load();
  const mjModel& m = scene.world->model();
  const int sun = mj_name2id(&m, mjOBJ_LIGHT, "sun"), lamp_a = mj_name2id(&m, mjOBJ_LIGHT, "lamp_a");
  ASSERT_GE(sun, 0);
  ASSERT_GE(lamp_a, 0);
  EXPECT_FALSE(m.light_active[lamp_a]);  // off as modelled
  const float sun_red = m.light_diffuse[3 * sun], sun_blue = m.light_diffuse[3 * sun + 2];
  const float specular = m.mat_specular[scene.box_material];

  GreenBoxTrialOptions o;
  o.world.green_things_min = o.world.green_things_max = 3;
  o.world.lamps_min = o.world.lamps_max = 2;
  o.world.temperature_min_k = o.world.temperature_max_k = 3000;
  o.world.sun_tilt_max_deg = 40;
  o.world.box_specular_min = o.world.box_specular_max = 0.7;
  o.world.floors = {"carpet"};
  const int beige = m.geom_matid[scene.floor_geom];
  std::mt19937_64 rng(5);
  const GreenBoxLayout l = SetUpGreenBoxTrial(scene, o, 0, true, rng);
  int green_things = 0;
  for (const PlacedLookalike& a : l.lookalikes) {
    ASSERT_TRUE(std::find(GreenThingKinds().begin(), GreenThingKinds().end(), a.kind) != GreenThingKinds().end()) << a.kind;
    const Eigen::Vector3d at = scene.world->body_pose(scene.lookalike_bodies.at(a.kind)).translation();
    EXPECT_LT(at.head<2>().cwiseAbs().maxCoeff(), 0.57) << a.kind;
    ++green_things;
  }
  EXPECT_EQ(green_things, 3);
  EXPECT_TRUE(m.light_active[lamp_a]);
  EXPECT_NEAR(m.light_diffuse[3 * sun] / m.light_diffuse[3 * sun + 2], LightColour(3000).x() / LightColour(3000).z(), 1e-5);
  const Eigen::Vector3d sun_dir(m.light_dir[3 * sun], m.light_dir[3 * sun + 1], m.light_dir[3 * sun + 2]);
  EXPECT_LE(std::acos(-sun_dir.z() / sun_dir.norm()) * 180 / M_PI, 40 + 1e-9);
  EXPECT_FLOAT_EQ(m.mat_specular[scene.box_material], 0.7f);
  EXPECT_EQ(l.floor, "carpet");
  EXPECT_EQ(m.geom_matid[scene.floor_geom], scene.floor_materials.at("carpet"));

  // The next trial's layout, with no world section, puts every light and the box's gloss back.
  std::mt19937_64 again(5);
  SetUpGreenBoxTrial(scene, GreenBoxTrialOptions(), 1, true, again);
  EXPECT_FALSE(m.light_active[lamp_a]);
  EXPECT_FLOAT_EQ(m.light_diffuse[3 * sun], sun_red);
  EXPECT_FLOAT_EQ(m.light_diffuse[3 * sun + 2], sun_blue);
  EXPECT_FLOAT_EQ(m.mat_specular[scene.box_material], specular);
  EXPECT_EQ(m.geom_matid[scene.floor_geom], beige);
  for (const std::string& kind : GreenThingKinds()) {
    EXPECT_GT(scene.world->body_pose(scene.lookalike_bodies.at(kind)).translation().head<2>().norm(), 5.0) << kind;
  }
}

// A warm light makes the rendered floor redder against blue than white light does.
TEST_F(GreenBoxLayoutTest, AWarmLightRendersAWarmerFloor) {
  GreenBoxScene scene = GreenBoxScene::Load();
  sim::RenderOptions r;
  r.width = 160, r.height = 120, r.labels = false, r.depth = false;
  auto red_over_blue = [&](double kelvin) {
    GreenBoxTrialOptions o;
    o.world.temperature_min_k = o.world.temperature_max_k = kelvin;
    std::mt19937_64 rng(3);
    SetUpGreenBoxTrial(scene, o, 0, false, rng);
    const cv::Scalar mean = cv::mean(scene.renderer->Render(*scene.world, "overview", r).rgb);
    return mean[0] / mean[2];
  };
  EXPECT_GT(red_over_blue(3000), 1.3 * red_over_blue(6500));
}

// A world section's fields are read with their bounds, and a bad one is named.
TEST(GreenBoxWorldFieldsTest, AreReadAndABadOneIsNamed) {
  auto load = [](const std::string& world) {
    return GreenBoxScenarioFromYaml(YAML::Load("kind: green_box\nworld:\n" + world), "w.yaml");
  };
  const GreenBoxTrialOptions o = load("  green_things: [1, 2]\n  lamps: [0, 2]\n  box_specular: [0, 0.5]\n"
                                      "  light_temperature_k: [3000, 6500]\n  sun_tilt_deg: 30\n");
  EXPECT_EQ(o.world.green_things_min, 1);
  EXPECT_EQ(o.world.green_things_max, 2);
  EXPECT_EQ(o.world.lamps_max, 2);
  EXPECT_EQ(o.world.box_specular_max, 0.5);
  EXPECT_EQ(o.world.temperature_min_k, 3000);
  EXPECT_EQ(o.world.sun_tilt_max_deg, 30);
  EXPECT_NE(testing::ErrorOf([&] { load("  lamps: [0, 3]\n"); }).find("w.yaml: world: field 'lamps' = [0, 3] must be whole numbers in [0, 2]"),
            std::string::npos);
  EXPECT_NE(testing::ErrorOf([&] { load("  light_temperature_k: [100, 6500]\n"); }).find("'light_temperature_k'"), std::string::npos);
  EXPECT_NE(testing::ErrorOf([&] { load("  green_things: [0.5, 1]\n"); }).find("'green_things'"), std::string::npos);
  EXPECT_NE(testing::ErrorOf([&] { load("  sun_tilt_deg: 70\n"); }).find("sun_tilt_deg"), std::string::npos);
  EXPECT_EQ(load("  floors: [wood, pattern]\n").world.floors, (std::vector<std::string>{"wood", "pattern"}));
  EXPECT_NE(testing::ErrorOf([&] { load("  floors: [marble]\n"); }).find("field 'floors' has 'marble': use beige, wood"), std::string::npos);
  EXPECT_NE(testing::ErrorOf([&] { load("  walls: [white]\n"); }).find("walls"), std::string::npos);
}

}  // namespace
}  // namespace seeksim::scenarios
