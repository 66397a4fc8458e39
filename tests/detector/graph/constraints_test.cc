// Every constraint kind on surfaces built by hand: a true and a false case each.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "detector/graph/constraint.h"
#include "detector/graph/has_handle.h"
#include "sim/check.h"
#include "sim/renderer.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::detector::graph {
namespace {

// A rectangular surface of size a x b centred at c with the given normal; points on it.
SurfaceNode Surface(const Eigen::Vector3d& c, const Eigen::Vector3d& normal, const Eigen::Vector3d& axis1, double a, double b) {
  SurfaceNode n;
  n.centroid_B = c;
  n.normal_B = normal.normalized();
  n.axis1_B = axis1.normalized();
  n.axis2_B = n.normal_B.cross(n.axis1_B);
  n.extent1 = a;
  n.extent2 = b;
  for (int i = 0; i <= 20; ++i) {
    for (int j = 0; j <= 20; ++j) {
      n.points_B.push_back(c + (i / 20.0 - 0.5) * a * n.axis1_B + (j / 20.0 - 0.5) * b * n.axis2_B);
    }
  }
  return n;
}

bool CheckNode(const std::string& yaml, const SurfaceNode& node) {
  const SceneGraph g = SceneGraph::FromParts({node}, {});
  return MakeConstraint(YAML::Load(yaml), "test")->Check(g, 0);
}

bool CheckEdge(const std::string& yaml, const SurfaceNode& a, const SurfaceNode& b, bool adjacent, double shared) {
  const SceneGraph g = SceneGraph::FromParts({a, b}, {{0, 1, adjacent, shared}});
  return MakeConstraint(YAML::Load(yaml), "test")->Check(g, 0, 1);
}

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ(), kFacingRobot = -Eigen::Vector3d::UnitX();
const SurfaceNode kTop = Surface({1.0, 0, 0.5}, kUp, Eigen::Vector3d::UnitY(), 0.5, 0.4);
const SurfaceNode kFront = Surface({0.8, 0, 0.35}, kFacingRobot, Eigen::Vector3d::UnitY(), 0.5, 0.3);

TEST(ConstraintTest, Size) {
  const std::string size = "{type: size, length: [0.3, 0.7], width: [0.25, 0.6]}";
  EXPECT_TRUE(CheckNode(size, kTop));
  EXPECT_FALSE(CheckNode(size, Surface({1, 0, 0.5}, kUp, Eigen::Vector3d::UnitY(), 0.5, 0.1)));
}

TEST(ConstraintTest, Orientation) {
  EXPECT_TRUE(CheckNode("{type: orientation, direction: up, max_angle_deg: 15}", kTop));
  EXPECT_FALSE(CheckNode("{type: orientation, direction: up, max_angle_deg: 15}", kFront));
  EXPECT_TRUE(CheckNode("{type: orientation, direction: horizontal, max_angle_deg: 15}", kFront));
  EXPECT_FALSE(CheckNode("{type: orientation, direction: horizontal, max_angle_deg: 15}", kTop));
}

TEST(ConstraintTest, Location) {
  const std::string box = "{type: location, min: [0.5, -0.5, 0.0], max: [1.5, 0.5, 1.0]}";
  EXPECT_TRUE(CheckNode(box, kTop));
  EXPECT_FALSE(CheckNode(box, Surface({1, 0, -0.5}, kUp, Eigen::Vector3d::UnitY(), 0.5, 0.4)));
}

TEST(ConstraintTest, PairwiseVertical) {
  const std::string pv = "{type: pairwise_vertical, max_angle_deg: 15}";
  EXPECT_TRUE(CheckEdge(pv, kTop, kFront, true, 0.4));
  EXPECT_FALSE(CheckEdge(pv, kTop, kFront, false, 0.0));  // not adjacent
  EXPECT_FALSE(CheckEdge(pv, kTop, Surface({1.3, 0, 0.5}, kUp, Eigen::Vector3d::UnitY(), 0.5, 0.4), true, 0.4));
}

TEST(ConstraintTest, ConvexBoxAgainstTheFailureCasesOfFigure4) {
  const std::string cb = "{type: convex_box, min_shared_boundary: 0.1, tolerance: 0.02}";
  // (a) a convex box: the top behind the front's plane, the front below the top's.
  const SurfaceNode top = Surface({1.05, 0, 0.5}, kUp, Eigen::Vector3d::UnitY(), 0.5, 0.5);
  const SurfaceNode front = Surface({0.8, 0, 0.25}, kFacingRobot, Eigen::Vector3d::UnitY(), 0.5, 0.5);
  EXPECT_TRUE(CheckEdge(cb, top, front, true, 0.5));
  // (c) not enough shared boundary.
  EXPECT_FALSE(CheckEdge(cb, top, front, true, 0.02));
  // (d) a concave corner: the wall stands on the top surface, in front of it.
  const SurfaceNode wall = Surface({1.3, 0, 0.75}, kFacingRobot, Eigen::Vector3d::UnitY(), 0.5, 0.5);
  EXPECT_FALSE(CheckEdge(cb, top, wall, true, 0.5));
  // (b) the top cuts through the front: the front extends above the top's plane.
  const SurfaceNode tall = Surface({0.8, 0, 0.5}, kFacingRobot, Eigen::Vector3d::UnitY(), 0.5, 0.6);
  EXPECT_FALSE(CheckEdge(cb, top, tall, true, 0.5));
}

class HasHandleTest : public testing::MujocoTest {};

// A board facing the camera, with or without a bar standing 4 cm off it.
SceneGraph BoardGraph(bool with_handle) {
  const std::string handle = with_handle ? R"(<geom type="capsule" fromto="0.96 -0.1 0.5 0.96 0.1 0.5" size="0.01"/>)" : "";
  sim::World world = sim::World::FromString(testing::SceneXml(R"(<geom type="box" pos="1.01 0 0.5" size="0.01 0.25 0.2"/>)" + handle +
                                                              R"(<camera name="eye" pos="0 0 0.5" xyaxes="0 -1 0 0 0 1" fovy="45"/>)"));
  sim::Renderer renderer(world);
  return SceneGraph::Build(renderer.Render(world, "eye"));
}

TEST_F(HasHandleTest, FindsABarInFrontOfABoardAndNothingOnABareOne) {
  const std::string yaml = "{type: has_handle, offset: [0.015, 0.07], length: [0.1, 0.3], max_width: 0.05, margin: 0.03, min_points: 40}";
  for (bool with_handle : {true, false}) {
    const SceneGraph g = BoardGraph(with_handle);
    int board = -1;
    for (const SurfaceNode& n : g.nodes()) {
      if (std::abs(n.normal_B.x()) > 0.9 && n.extent1 > 0.3) board = n.id;
    }
    ASSERT_GE(board, 0) << "the board was not segmented";
    const HasHandleConstraint c(YAML::Load(yaml), "test");
    const auto handle = c.FindHandle(g, g.nodes()[board]);
    EXPECT_EQ(handle.has_value(), with_handle);
    if (handle) {
      EXPECT_LT((*handle - Eigen::Vector3d(0.955, 0, 0.5)).norm(), 0.015);
    }
  }
}

TEST(ConstraintFactoryTest, BadParametersNameTheFieldAndValue) {
  try {
    MakeConstraint(YAML::Load("{type: size, length: [0.7, 0.3], width: [0.25, 0.6]}"), "drawer.yaml: nodes.top.constraints[0]");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("drawer.yaml: nodes.top.constraints[0]: field 'length' = [0.7, 0.3] must have min <= max"));
  }
  EXPECT_THROW(MakeConstraint(YAML::Load("{type: size, width: [0.25, 0.6]}"), "x"), Error);
  EXPECT_THROW(MakeConstraint(YAML::Load("{type: colour}"), "x"), Error);
  EXPECT_THROW(MakeConstraint(YAML::Load("{type: orientation, direction: sideways, max_angle_deg: 5}"), "x"), Error);
}

}  // namespace
}  // namespace seeksim::detector::graph
