// The interaction's world model from ground truth and from the robot's own
// perception of the kitchen (the tabletop plane and objects, the microwave by
// its graph template), compared with ground truth.

#include "scenarios/interaction/interaction_world.h"

#include <gtest/gtest.h>

#include <sstream>

#include "scenarios/experiments/scene_catalog.h"
#include "sim/check.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::scenarios {
namespace {

class InteractionWorldTest : public testing::MujocoTest {};

TEST_F(InteractionWorldTest, GroundTruthGivesTheBodiesTheTabletopAndTheAreas) {
  const InteractionScenario s = InteractionScenario::Load("pointing_heat_mug");
  const sim::World world = LoadScene(ResolveScene(s.scene));
  const planner::WorldModel w = WorldModelFromTruth(world, s);
  EXPECT_NEAR(w.table_point_B.z(), -0.18, 1e-6);  // the table top of models/objects/kitchen.xml
  const planner::WorldObject& mug = w.objects[w.IndexOf("mug")];
  EXPECT_TRUE(mug.movable);
  EXPECT_NEAR(mug.size.z(), 0.0971, 1e-6);  // the 0.096 m body with its 0.6 mm inside disc on top
  EXPECT_FALSE(w.objects[w.IndexOf("microwave")].movable);
  ASSERT_TRUE(w.AreaAt({1.62, -0.58, -0.18}).has_value());
  EXPECT_EQ(w.areas[*w.AreaAt({1.62, -0.58, -0.18})].verb, "heat");
  InteractionScenario bad = s;
  bad.tabletop_objects.push_back("teapot");
  try {
    WorldModelFromTruth(world, bad);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no body 'teapot'"), std::string::npos) << e.what();
  }
}

TEST_F(InteractionWorldTest, PerceptionFindsTheTableTheMugAndTheMicrowave) {
  const InteractionScenario s = InteractionScenario::Load("pointing_heat_mug_perceived");
  sim::World world = LoadScene(ResolveScene(s.scene));
  const planner::WorldModel truth = WorldModelFromTruth(world, s);
  sim::Arm arm(world, ResolveScene(s.scene).arm_joints, ResolveScene(s.scene).robot_camera);
  HandRig rig(world);
  sim::Renderer renderer(world);
  std::mt19937_64 rng(3);
  std::ostringstream log;
  const planner::WorldModel w = WorldModelFromDetection(world, arm, rig, renderer, s, truth, rng, log);
  EXPECT_NEAR(w.table_point_B.z(), -0.18, 0.01);
  EXPECT_GT(w.table_normal_B.z(), std::cos(3 * M_PI / 180));
  const planner::WorldObject& mug = w.objects[w.IndexOf("mug")];
  EXPECT_EQ(mug.source, "detection");
  EXPECT_LT((mug.centre_B - truth.objects[truth.IndexOf("mug")].centre_B).norm(), 0.03) << mug.centre_B.transpose();
  const planner::WorldObject& microwave = w.objects[w.IndexOf("microwave")];
  EXPECT_EQ(microwave.source, "detection") << log.str();
  EXPECT_LT((microwave.centre_B - truth.objects[truth.IndexOf("microwave")].centre_B).norm(), 0.06) << microwave.centre_B.transpose();
  EXPECT_EQ(w.objects[w.IndexOf("fridge")].source, "map");  // declared in perception.map
  // What perception missed is reported, never filled in from the truth (the shallow bowl's rim is
  // often too thin a cluster to pass as the bowl).
  for (const std::string& name : w.missing) {
    EXPECT_THROW(w.IndexOf(name), Error) << name;
    EXPECT_NE(name, "mug");
  }
  // The heat area comes from the detected microwave and still holds the script's drag target.
  ASSERT_TRUE(w.AreaAt({1.62, -0.58, -0.18}).has_value());
  EXPECT_EQ(w.areas[*w.AreaAt({1.62, -0.58, -0.18})].name, "microwave");
}

}  // namespace
}  // namespace seeksim::scenarios
