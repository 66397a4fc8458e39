// The shipped scenes: they load without MuJoCo warnings, their robots hold
// still under their servos, every camera renders, and what each scene is for
// is in view of the robot's camera at its "home" keyframe.

#include "scenarios/experiments/scene_catalog.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/arm.h"
#include "sim/check.h"
#include "sim/ground_truth.h"
#include "sim/renderer.h"
#include "sim/world.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::scenarios {
namespace {

using ::testing::HasSubstr;

class ShippedSceneTest : public testing::MujocoTest, public ::testing::WithParamInterface<SceneInfo> {};

const sim::VisibleTruth& Find(const std::vector<sim::VisibleTruth>& v, const std::string& name) {
  for (const auto& t : v) {
    if (t.object.name == name) return t;
  }
  throw std::runtime_error("no object " + name);
}

TEST_P(ShippedSceneTest, LoadsHoldsStillAndRendersEveryCamera) {
  const SceneInfo& scene = GetParam();
  sim::World world = sim::World::FromFile(scene.path);
  world.Reset(scene.keyframe);
  const std::vector<double> q0(world.data().qpos, world.data().qpos + world.model().nq);
  world.Step(500);  // 1 s
  // Servo-driven joints stay where the keyframe put them (free objects may settle a little).
  for (int j = 0; j < world.model().njnt; ++j) {
    if (world.model().jnt_type[j] != mjJNT_HINGE) continue;
    const int a = world.model().jnt_qposadr[j];
    EXPECT_NEAR(world.data().qpos[a], q0[a], 2e-3) << world.name_of(mjOBJ_JOINT, j);
  }
  sim::Renderer renderer(world);
  sim::RenderOptions small;
  small.width = 160;
  small.height = 120;
  for (const std::string& camera : world.camera_names()) {
    const sim::RgbdFrame frame = renderer.Render(world, camera, small);
    EXPECT_GT(cv::countNonZero(frame.depth == frame.depth), 160 * 120 / 4) << camera;
  }
  EXPECT_GE(world.camera_id(scene.robot_camera), 0);
  EXPECT_GE(world.site_id(scene.robot_camera), 0);
}

INSTANTIATE_TEST_SUITE_P(Shipped, ShippedSceneTest, ::testing::ValuesIn(ShippedScenes()),
                         [](const auto& info) { return info.param.name; });

class SceneContentTest : public testing::MujocoTest {
 protected:
  std::vector<sim::VisibleTruth> HomeView(const std::string& name, sim::World** out = nullptr) {
    const SceneInfo scene = ResolveScene(name);
    world_ = std::make_unique<sim::World>(sim::World::FromFile(scene.path));
    world_->Reset(scene.keyframe);
    sim::Renderer renderer(*world_);
    frame_ = renderer.Render(*world_, scene.robot_camera);
    if (out) *out = world_.get();
    return sim::VisibleObjects(*world_, frame_);
  }
  std::unique_ptr<sim::World> world_;
  sim::RgbdFrame frame_;
};

TEST_F(SceneContentTest, BaxterWristCameraSeesTheDrawerCabinetWhole) {
  const auto visible = HomeView("baxter_drawer");
  const sim::VisibleTruth& cabinet = Find(visible, "drawer_cabinet");
  EXPECT_GT(cabinet.visible_pixels, 640 * 480 / 20);
  // Not cut by the image border: the box of the mask stays inside.
  EXPECT_GT(cabinet.bbox.x, 0);
  EXPECT_GT(cabinet.bbox.y, 0);
  EXPECT_LT(cabinet.bbox.br().x, 640);
  // Its top surface is in seed 000's size range: length 0.3-0.7 m, width 0.25-0.6 m.
  const Eigen::Vector3d size = 2 * cabinet.object.box_half_extents;
  const double length = std::max(size.x(), size.y()), width = std::min(size.x(), size.y());
  EXPECT_GT(length, 0.3);
  EXPECT_LT(length, 0.7);
  EXPECT_GT(width, 0.25);
  EXPECT_LT(width, 0.6);
}

TEST_F(SceneContentTest, BaxterWristCameraSeesThePointingHand) {
  const auto visible = HomeView("baxter_pointing");
  EXPECT_GT(Find(visible, "hand_arm").visible_pixels, 2000);
  EXPECT_GT(Find(visible, "table").visible_pixels, 20000);
}

TEST_F(SceneContentTest, St12HandCameraSeesTheGreenBoxFromHome) {
  const auto visible = HomeView("st12_green_box");
  const sim::VisibleTruth& box = Find(visible, "green_box");
  EXPECT_GT(box.visible_pixels, 200);
  // And it is green in the image: mean G well above R and B over its mask.
  const cv::Scalar mean = cv::mean(frame_.rgb, box.mask);
  EXPECT_GT(mean[1], 1.3 * mean[0]);
  EXPECT_GT(mean[1], 1.3 * mean[2]);
}

TEST(SceneCatalogTest, UnknownSceneNamesTheShippedOnes) {
  try {
    ResolveScene("kitchen_of_dreams");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("'kitchen_of_dreams' is neither a shipped scene (baxter_drawer"));
  }
}

}  // namespace
}  // namespace seeksim::scenarios
