#include "detector/graph/up_direction.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/check.h"
#include "sim/renderer.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::detector::graph {
namespace {

using testing::SceneXml;

class UpDirectionTest : public testing::MujocoTest {};

// The floor (SceneXml's), a table on it and a wall behind, seen by a camera 1.4 m up, pitched down and rolled a little.
const char* kRoom = R"(
  <body name="table" pos="1.6 0 0.375">
    <geom name="table_top" type="box" size="0.4 0.5 0.375" rgba="0.7 0.5 0.3 1"/>
  </body>
  <geom name="wall" type="box" pos="3.2 0 1.2" size="0.05 3 1.2" rgba="0.9 0.9 0.8 1"/>
  <camera name="eye" pos="0 0.1 1.4" xyaxes="0.1 -1 0 0.55 0.05 0.83" fovy="55"/>)";

TEST_F(UpDirectionTest, TheFloorGivesUpWithinADegreeAndTheCameraHeight) {
  sim::World world = sim::World::FromString(SceneXml(kRoom));
  sim::Renderer renderer(world);
  sim::RgbdFrame frame = renderer.Render(world, "eye");
  const Eigen::Vector3d true_up_C = frame.X_BC.linear().transpose() * Eigen::Vector3d::UnitZ();
  frame.X_BC = Eigen::Isometry3d::Identity();
  // The floor meets the table's front at a concave crease: without the remainder split, PCL chains
  // the two into one region and refuses it (the table top would give up, and its height).
  SegmentationOptions segmentation;
  segmentation.split_remainder = true;
  const UpEstimate up = EstimateUp(SceneGraph::Build(frame, segmentation));
  ASSERT_TRUE(up.from_plane) << up.Describe();
  EXPECT_LT(std::acos(std::min(1.0, up.up_C.dot(true_up_C))) * 180 / M_PI, 1.0) << up.Describe();
  EXPECT_NEAR(up.height, 1.4, 0.02) << "the floor, not the table top, gives the origin";
  // The base frame it gives: z up, the camera straight above the origin, looking along +x.
  const Eigen::Isometry3d& X = up.X_BC;
  EXPECT_NEAR((X.linear() * up.up_C - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-9);
  EXPECT_NEAR(X.translation().head<2>().norm(), 0, 1e-9);
  EXPECT_NEAR(X.translation().z(), up.height, 1e-9);
  EXPECT_GT((X.linear() * Eigen::Vector3d::UnitZ()).x(), 0.5);
}

TEST_F(UpDirectionTest, AFrameWithoutAFloorFallsBackToALevelCamera) {
  // Only the wall, seen head on: its normal is 90 deg from the camera's up.
  sim::World world = sim::World::FromString(SceneXml(R"(
    <geom name="wall" type="box" pos="2 0 1.2" size="0.05 3 3" rgba="0.9 0.9 0.8 1"/>
    <camera name="eye" pos="0 0 1.2" xyaxes="0 -1 0 0 0 1" fovy="45"/>)"));
  sim::Renderer renderer(world);
  sim::RgbdFrame frame = renderer.Render(world, "eye");
  frame.X_BC = Eigen::Isometry3d::Identity();
  const UpEstimate up = EstimateUp(SceneGraph::Build(frame));
  EXPECT_FALSE(up.from_plane);
  EXPECT_NEAR((up.up_C + Eigen::Vector3d::UnitY()).norm(), 0, 1e-12);
  EXPECT_NE(up.Describe().find("level"), std::string::npos);
}

TEST(UpOptions, RefusesOutOfRangeValues) {
  UpOptions o;
  o.max_angle_deg = 0;
  EXPECT_THROW(o.Validate(), Error);
  o = UpOptions();
  o.min_fraction = 1.5;
  EXPECT_THROW(o.Validate(), Error);
}

}  // namespace
}  // namespace seeksim::detector::graph
