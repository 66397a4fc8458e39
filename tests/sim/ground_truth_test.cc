#include "sim/ground_truth.h"

#include <gtest/gtest.h>

#include "sim/check.h"
#include "sim/renderer.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::sim {
namespace {

using testing::SceneXml;

class GroundTruthTest : public testing::MujocoTest {};

const char* kScene = R"(
  <body name="crate" pos="0.3 -0.2 0.1" euler="0 0 0.5">
    <geom type="box" size="0.1 0.05 0.1"/>
    <body name="lid" pos="0 0 0.12"><geom type="box" size="0.1 0.05 0.02"/></body>
  </body>
  <body name="hidden" pos="3 3 0.1"><geom type="sphere" size="0.1"/></body>
  <camera name="down" pos="0.3 -0.2 1.5" fovy="45"/>)";

TEST_F(GroundTruthTest, TopLevelBodiesWithTheirPoseAndBox) {
  World world = World::FromString(SceneXml(kScene));
  const std::vector<ObjectTruth> objects = ObjectsInWorld(world);
  ASSERT_EQ(objects.size(), 2u);
  const ObjectTruth& crate = objects[0];
  EXPECT_EQ(crate.name, "crate");
  EXPECT_TRUE(crate.X_BO.translation().isApprox(Eigen::Vector3d(0.3, -0.2, 0.1)));
  // The lid extends the box up to 0.14 above the crate origin; the body spans -0.1 .. 0.14.
  EXPECT_TRUE(crate.box_half_extents.isApprox(Eigen::Vector3d(0.1, 0.05, 0.12), 1e-9));
  EXPECT_TRUE(crate.box_center_O.isApprox(Eigen::Vector3d(0, 0, 0.02), 1e-9));
  const auto corners = crate.BoxCornersInBase();
  ASSERT_EQ(corners.size(), 8u);
  double lowest = 1e9;
  for (const auto& c : corners) lowest = std::min(lowest, c.z());
  EXPECT_NEAR(lowest, 0.0, 1e-9);  // resting on the floor
}

TEST_F(GroundTruthTest, VisibleMaskCountsTheSubtreesPixels) {
  World world = World::FromString(SceneXml(kScene));
  Renderer renderer(world);
  const RgbdFrame frame = renderer.Render(world, "down");
  const auto visible = VisibleObjects(world, frame);
  ASSERT_EQ(visible.size(), 2u);
  EXPECT_GT(visible[0].visible_pixels, 3000);  // 0.2 x 0.1 m seen from 1.26 m
  EXPECT_TRUE(visible[0].bbox.contains(cv::Point(320, 240)));
  EXPECT_EQ(visible[1].visible_pixels, 0);  // out of view
  int labelled = 0;
  for (int v = 0; v < frame.height(); ++v) {
    for (int u = 0; u < frame.width(); ++u) {
      const int b = frame.body_labels.at<int>(v, u);
      if (b == world.body_id("crate") || b == world.body_id("lid")) ++labelled;
    }
  }
  EXPECT_EQ(visible[0].visible_pixels, labelled);
  RenderOptions no_labels;
  no_labels.labels = false;
  EXPECT_THROW(VisibleObjects(world, renderer.Render(world, "down", no_labels)), Error);
}

}  // namespace
}  // namespace seeksim::sim
