#include "sim/world.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include "sim/check.h"
#include "tests/support/mujoco_test.h"
#include "tests/support/error_of.h"

namespace seeksim::sim {
namespace {

using ::testing::HasSubstr;
using testing::SceneXml;

class WorldTest : public testing::MujocoTest {};

using testing::ErrorOf;

TEST_F(WorldTest, LoadsFromStringAndLooksUpNames) {
  World world = World::FromString(SceneXml(R"(
    <body name="ball" pos="0 0 1"><freejoint name="ball_free"/><geom name="ball_geom" type="sphere" size="0.05"/></body>
    <camera name="cam" pos="0 0 2"/>)"));
  EXPECT_EQ(world.body_id("ball"), 1);
  EXPECT_GE(world.geom_id("ball_geom"), 0);
  EXPECT_EQ(world.camera_id("cam"), 0);
  EXPECT_GE(world.joint_id("ball_free"), 0);
  EXPECT_THAT(world.camera_names(), ::testing::ElementsAre("cam"));
  EXPECT_NEAR(world.body_pose(world.body_id("ball")).translation().z(), 1.0, 1e-12);
}

TEST_F(WorldTest, UnknownNamesThrowNamingKindAndName) {
  World world = World::FromString(SceneXml(""));
  EXPECT_THAT(ErrorOf([&] { world.body_id("nope"); }), HasSubstr("unknown body 'nope'"));
  EXPECT_THAT(ErrorOf([&] { world.camera_id("wrist"); }), HasSubstr("unknown camera 'wrist'"));
  EXPECT_THAT(ErrorOf([&] { world.joint_id("j"); }), HasSubstr("unknown joint 'j'"));
  EXPECT_THAT(ErrorOf([&] { world.Reset("nokey"); }), HasSubstr("unknown keyframe 'nokey'"));
}

TEST_F(WorldTest, StepAdvancesSimulatedTimeAndPhysicsActs) {
  World world = World::FromString(SceneXml(R"(
    <body name="ball" pos="0 0 1"><freejoint/><geom type="sphere" size="0.05"/></body>)"));
  world.Step(150);  // 0.3 s at the default 2 ms step
  EXPECT_NEAR(world.time(), 0.3, 1e-9);
  // Free fall from 1 m for 0.3 s: z = 1 - g t^2 / 2 = 0.5586 (before it reaches the floor).
  EXPECT_NEAR(world.data().qpos[2], 1.0 - 0.5 * 9.81 * 0.09, 0.01);
}

TEST_F(WorldTest, MissingFileNamesThePath) {
  EXPECT_THAT(ErrorOf([] { World::FromFile("/no/such/scene.xml"); }),
              HasSubstr("MJCF '/no/such/scene.xml': no such file"));
}

TEST_F(WorldTest, NonFiniteNumbersAreErrorsAndNothingIsWrittenToTheWorkingDirectory) {
  const std::filesystem::path cwd = std::filesystem::current_path();
  std::filesystem::remove(cwd / "MUJOCO_LOG.TXT");
  const std::string camera = ErrorOf([] {
    World::FromString("<mujoco><worldbody><camera name='c' pos='nan 0 1'/></worldbody></mujoco>", "nan_camera.xml");
  });
  // MuJoCo's own warning is the error (and, were it silent, the model's non-finite numbers are named).
  EXPECT_THAT(camera, HasSubstr("MuJoCo warning in loading MJCF 'nan_camera.xml': XML contains a 'NaN'"));
  const std::string body = ErrorOf([] {
    World::FromString("<mujoco><worldbody><body name='b' pos='0 nan 0'><geom size='0.1'/></body></worldbody></mujoco>",
                      "nan_body.xml");
  });
  EXPECT_THAT(body, HasSubstr("MuJoCo warning in loading MJCF 'nan_body.xml'"));
  EXPECT_FALSE(std::filesystem::exists(cwd / "MUJOCO_LOG.TXT"));
  EXPECT_THAT(ErrorOf([] { World::FromFile("/dev/zero"); }), HasSubstr("MJCF '/dev/zero' is not a regular file"));
}

TEST_F(WorldTest, MalformedXmlNamesTheFileAndMujocosMessage) {
  const std::string path = ::testing::TempDir() + "/malformed.xml";
  std::ofstream(path) << "<mujoco><worldbody><body></worldbody></mujoco>";
  const std::string error = ErrorOf([&] { World::FromFile(path); });
  EXPECT_THAT(error, HasSubstr("cannot load MJCF '" + path + "'"));
  EXPECT_THAT(error, HasSubstr("XML"));
}

TEST_F(WorldTest, SchemaErrorsCarryMujocosMessage) {
  const std::string error = ErrorOf([] {
    World::FromString("<mujoco><worldbody><geom type=\"box\" size=\"-1 1 1\"/></worldbody></mujoco>",
                      "negative.xml");
  });
  EXPECT_THAT(error, HasSubstr("cannot load MJCF 'negative.xml'"));
}

TEST_F(WorldTest, NonFiniteStateIsAnErrorNotHidden) {
  World world = World::FromString(SceneXml(R"(
    <body name="ball" pos="0 0 1"><freejoint/><geom type="sphere" size="0.05"/></body>)"));
  world.data().qvel[0] = std::numeric_limits<double>::quiet_NaN();
  // MuJoCo's own handler would print and reset; the fixture's handler records
  // a failure, so install a quiet one for this expected warning.
  mju_user_warning = [](const char*) {};
  EXPECT_THAT(ErrorOf([&] { world.Step(1); }), HasSubstr("MuJoCo warning in Step"));
}

TEST_F(WorldTest, ResetToKeyframeHoldsServos) {
  World held = World::FromString(R"(<mujoco>
    <worldbody><body name="link" pos="0 0 1">
      <joint name="hinge" type="hinge" axis="0 1 0" damping="2" armature="0.01"/>
      <geom type="capsule" fromto="0 0 0 0.5 0 0" size="0.03"/></body></worldbody>
    <actuator><position name="hinge" joint="hinge" kp="200"/></actuator>
    <keyframe><key name="up" qpos="0.7"/></keyframe></mujoco>)");
  held.Reset("up");
  EXPECT_DOUBLE_EQ(held.data().ctrl[0], 0.7);
  // Gravity compensation plus the servo hold the link where the keyframe put it.
  held.Step(1000);
  EXPECT_NEAR(held.data().qpos[0], 0.7, 1e-4);
}

// An arm whose links collide with nothing, over a floor and a static block: no two geoms can touch.
const char* kArmOverStaticBlock = R"(<mujoco>
    <compiler angle="radian" autolimits="true"/>
    <worldbody>
      <geom name="floor" type="plane" size="2 2 0.1"/>
      <body name="block" pos="0.4 0 0.05"><geom type="box" size="0.05 0.05 0.05"/></body>
      <body name="link" pos="0 0 0.5">
        <joint name="hinge" type="hinge" axis="0 1 0" damping="2" armature="0.01" range="-1.5 1.5"/>
        <geom type="capsule" fromto="0 0 0 0.5 0 0" size="0.03" contype="0" conaffinity="0"/></body>
    </worldbody>
    <actuator><position name="hinge" joint="hinge" kp="200" ctrlrange="-1.5 1.5"/></actuator></mujoco>)";

TEST_F(WorldTest, CollisionDetectionIsOffWhereNoTwoGeomsCanTouchAndTheMotionIsUnchanged) {
  World world = World::FromString(kArmOverStaticBlock);
  EXPECT_FALSE(world.contacts_possible());
  // The same model in plain MuJoCo, collision detection on: the swing matches to the last bit.
  char error[512] = "";
  auto vfs_storage = std::make_unique<mjVFS>();  // about 2 MB: not on the stack
  mjVFS& vfs = *vfs_storage;
  mj_defaultVFS(&vfs);
  const std::string xml = kArmOverStaticBlock;
  ASSERT_EQ(mj_makeEmptyFileVFS(&vfs, "arm.xml", static_cast<int>(xml.size())), 0);
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs.filedata[mj_findFileVFS(&vfs, "arm.xml")]));
  mjModel* m = mj_loadXML("arm.xml", &vfs, error, sizeof error);
  ASSERT_NE(m, nullptr) << error;
  EXPECT_EQ(m->opt.disableflags & mjDSBL_CONTACT, 0);
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  for (int i = 0; i < 400; ++i) {
    world.data().ctrl[0] = d->ctrl[0] = 1.2 * std::min(1.0, i / 200.0);  // a 1.2 rad swing
    // World::Step compensates gravity on servo-driven joints; so does this loop.
    d->qfrc_applied[0] = d->qfrc_bias[0];
    mj_step(m, d);
    world.Step(1);
    ASSERT_EQ(world.data().qpos[0], d->qpos[0]) << "step " << i;
    ASSERT_EQ(world.data().qvel[0], d->qvel[0]) << "step " << i;
  }
  EXPECT_GT(d->qpos[0], 1.0);
  mj_deleteData(d);
  mj_deleteModel(m);
  mj_deleteVFS(&vfs);
}

TEST_F(WorldTest, ABodyThatCanTouchKeepsItsContacts) {
  // A free ball over the floor, a ball that can touch only the floor, and the ST12's shipped scene
  // (its arm collides with nothing and every object on its floor is static).
  World ball = World::FromString(SceneXml(R"(
    <body name="ball" pos="0 0 0.2"><freejoint/><geom type="sphere" size="0.05"/></body>)"));
  EXPECT_TRUE(ball.contacts_possible());
  ball.Step(1000);  // 2 s: fallen, and resting on the floor
  EXPECT_GT(ball.data().ncon, 0);
  EXPECT_NEAR(ball.data().qpos[2], 0.05, 0.002);
  World only_floor = World::FromString(SceneXml(R"(
    <body name="ball" pos="0 0 0.2"><freejoint/><geom type="sphere" size="0.05" contype="0" conaffinity="1"/></body>)"));
  EXPECT_TRUE(only_floor.contacts_possible());
  EXPECT_FALSE(World::FromFile(testing::ScenePath("st12_green_box")).contacts_possible());
}

}  // namespace
}  // namespace seeksim::sim
