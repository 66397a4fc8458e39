// Every constraint kind on surfaces built by hand: a true and a false case each.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "detector/graph/constraint.h"
#include "detector/graph/hand_shape.h"
#include "detector/graph/has_handle.h"
#include <opencv2/imgproc.hpp>
#include "sim/check.h"
#include "sim/renderer.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::detector::graph {
namespace {

// A rectangular surface of size a x b centred at c with the given normal; points on it.
SurfaceNode Surface(const Eigen::Vector3d& c, const Eigen::Vector3d& normal, const Eigen::Vector3d& axis1, double a, double b) {
  SurfaceNode n;
  n.centroid_B = c;
  n.centre_B = c;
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

// A white door 3 m away (a Kinect's depth step there is 2-4 cm) with, flush on it, a dark vertical
// bar (a handle, 12 x 2 cm), a dashed dark line from its top to its foot (a gap between doors, whose
// contrast comes and goes), a dark panel 28 cm tall (the darker side of a step along its edge) and a
// dark post 60 cm in front of it: by colour the bar alone is a handle; by depth nothing is.
TEST_F(HasHandleTest, ByColourFindsAFlushBarAloneOnADoor) {
  sim::World world = sim::World::FromString(testing::SceneXml(R"(
    <geom type="box" pos="3.01 0 0.8" size="0.01 0.5 0.7" rgba="0.9 0.9 0.9 1"/>
    <geom type="box" pos="2.998 0.15 0.8" size="0.002 0.01 0.06" rgba="0.3 0.3 0.3 1"/>
    <geom type="box" pos="2.998 -0.1 0.20" size="0.002 0.004 0.075" rgba="0.3 0.3 0.3 1"/>
    <geom type="box" pos="2.998 -0.1 0.40" size="0.002 0.004 0.075" rgba="0.3 0.3 0.3 1"/>
    <geom type="box" pos="2.998 -0.1 0.60" size="0.002 0.004 0.075" rgba="0.3 0.3 0.3 1"/>
    <geom type="box" pos="2.998 -0.1 0.80" size="0.002 0.004 0.075" rgba="0.3 0.3 0.3 1"/>
    <geom type="box" pos="2.998 -0.1 1.00" size="0.002 0.004 0.075" rgba="0.3 0.3 0.3 1"/>
    <geom type="box" pos="2.998 -0.1 1.20" size="0.002 0.004 0.075" rgba="0.3 0.3 0.3 1"/>
    <geom type="box" pos="2.998 -0.1 1.40" size="0.002 0.004 0.075" rgba="0.3 0.3 0.3 1"/>
    <geom type="box" pos="2.998 -0.35 0.8" size="0.002 0.1 0.14" rgba="0.4 0.4 0.4 1"/>
    <geom type="cylinder" fromto="2.4 0.32 0.7 2.4 0.32 0.86" size="0.012" rgba="0.3 0.3 0.3 1"/>
    <camera name="eye" pos="0 0 0.8" xyaxes="0 -1 0 0 0 1" fovy="45"/>)"));
  sim::Renderer renderer(world);
  const SceneGraph g = SceneGraph::Build(renderer.Render(world, "eye"));
  int door = -1;
  for (const SurfaceNode& n : g.nodes()) {
    if (std::abs(n.normal_B.x()) > 0.9 && n.extent1 > 1.0) door = n.id;
  }
  ASSERT_GE(door, 0) << "the door was not segmented";
  const HasHandleConstraint colour(YAML::Load("{type: has_handle, by: colour, length: [0.06, 0.35], max_width: 0.04, margin: 0.02}"), "test");
  const std::vector<FoundHandle> found = colour.FindHandles(g, g.node(door));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_LT((found[0].centre_B - Eigen::Vector3d(3.0, 0.15, 0.8)).norm(), 0.02);
  EXPECT_NEAR(found[0].length, 0.12, 0.02);
  // Only horizontal bars: none.
  const HasHandleConstraint horizontal(
      YAML::Load("{type: has_handle, by: colour, length: [0.06, 0.35], max_width: 0.04, margin: 0.02, direction: horizontal}"), "test");
  EXPECT_TRUE(horizontal.FindHandles(g, g.node(door)).empty());
  const HasHandleConstraint depth(
      YAML::Load("{type: has_handle, offset: [0.015, 0.07], length: [0.06, 0.35], max_width: 0.05, margin: 0.02, min_points: 10}"), "test");
  EXPECT_FALSE(depth.FindHandle(g, g.node(door)).has_value());
  // Fields of the other mode are refused.
  EXPECT_THROW(HasHandleConstraint(YAML::Load("{type: has_handle, by: colour, length: [0.06, 0.35], max_width: 0.04, margin: 0.02, min_points: 10}"), "test"), Error);
  EXPECT_THROW(HasHandleConstraint(YAML::Load("{type: has_handle, by: smell, length: [0.06, 0.35], max_width: 0.04, margin: 0.02}"), "test"), Error);
}

// A flat surface drawn as a mask at 2 mm per pixel, lying on the plane z = 0.1 of the base frame turned by
// `yaw`: the graph (with organized points) and its one node, built as SceneGraph::FromLabels would.
SceneGraph MaskGraph(const cv::Mat& mask, double yaw) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  cv::Mat points(mask.size(), CV_32FC3, cv::Scalar::all(NAN));
  SurfaceNode n;
  for (int v = 0; v < mask.rows; ++v) {
    for (int u = 0; u < mask.cols; ++u) {
      if (!mask.at<unsigned char>(v, u)) continue;
      const Eigen::Vector3d p = R * Eigen::Vector3d(0.002 * u, 0.002 * v, 0) + Eigen::Vector3d(0.8, 0.2, 0.1);
      points.at<cv::Vec3f>(v, u) = cv::Vec3f(p.x(), p.y(), p.z());
      n.pixels.emplace_back(u, v);
      n.points_B.push_back(p);
    }
  }
  PrincipalExtents(n.points_B, n.centroid_B, n.axis1_B, n.axis2_B, n.normal_B, n.extent1, n.extent2, &n.centre_B);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);  // dense, as the graph keeps it
  n.contour = contours.at(0);
  return SceneGraph::FromParts({n}, {}, points);
}

// The back of a hand (90 x 80 mm) with the index finger (90 x 19 mm) along one side, or without it.
cv::Mat HandMask(bool finger) {
  cv::Mat mask = cv::Mat::zeros(60, 110, CV_8UC1);
  cv::rectangle(mask, cv::Rect(5, 10, 45, 40), cv::Scalar(255), cv::FILLED);
  if (finger) cv::rectangle(mask, cv::Rect(50, 10, 45, 10), cv::Scalar(255), cv::FILLED);
  return mask;
}

// A box's face from a disc: rectangularity (pi/4) lets the disc through, the straight edges do not;
// a rectangle passes both, whole or cut off by the image's border.
TEST(ConstraintTest, RectangleStraightEdgesTellADiscFromABoxFace) {
  const auto rectangle = [](const std::string& extra) {
    return MakeConstraint(YAML::Load("{type: rectangle, min_fill: 0.85, min_rectangularity: 0.75, occluder_distance: 0.01" +
                                     extra + "}"), "test");
  };
  const std::unique_ptr<Constraint> loose = rectangle(""), straight = rectangle(", min_straight_edges: 0.8");
  cv::Mat disc = cv::Mat::zeros(140, 140, CV_8UC1), cut_disc = cv::Mat::zeros(140, 100, CV_8UC1);
  cv::circle(disc, {70, 70}, 60, cv::Scalar(255), cv::FILLED);     // 0.24 m across
  cv::circle(cut_disc, {60, 70}, 60, cv::Scalar(255), cv::FILLED);  // cut by the right border
  cv::Mat face = cv::Mat::zeros(140, 140, CV_8UC1), cut_face = cv::Mat::zeros(140, 100, CV_8UC1);
  cv::rectangle(face, cv::Rect(20, 30, 100, 70), cv::Scalar(255), cv::FILLED);
  cv::rectangle(cut_face, cv::Rect(20, 30, 80, 70), cv::Scalar(255), cv::FILLED);
  for (double yaw : {0.0, 0.6}) {
    EXPECT_TRUE(loose->Check(MaskGraph(disc, yaw), 0)) << "yaw " << yaw;
    EXPECT_FALSE(straight->Check(MaskGraph(disc, yaw), 0)) << "yaw " << yaw;
    EXPECT_FALSE(straight->Check(MaskGraph(cut_disc, yaw), 0)) << "yaw " << yaw;
    EXPECT_TRUE(straight->Check(MaskGraph(face, yaw), 0)) << "yaw " << yaw;
    EXPECT_TRUE(straight->Check(MaskGraph(cut_face, yaw), 0)) << "yaw " << yaw;
  }
  EXPECT_THROW(rectangle(", min_straight_edges: 1.5"), Error);
}

constexpr const char* kHandShape = R"({type: hand_shape, min_overlap: 0.7, max_solidity: 0.85,
  outline: [[0.005, -0.04], [0.095, -0.04], [0.095, 0.0175], [0.183, 0.0175], [0.183, 0.0365], [0.095, 0.0365], [0.095, 0.04], [0.005, 0.04]]})";

TEST(ConstraintTest, HandShapeMatchesAPointingHandInAnyPoseAndNotAPalmOrABoard) {
  const HandShapeConstraint c(YAML::Load(kHandShape), "test");
  for (double yaw : {0.0, 0.7, 2.5}) {
    const SceneGraph hand = MaskGraph(HandMask(true), yaw);
    EXPECT_TRUE(c.Check(hand, 0)) << "yaw " << yaw << ": overlap " << c.Measure(hand, hand.nodes()[0]).overlap;
    const SceneGraph palm = MaskGraph(HandMask(false), yaw);
    EXPECT_FALSE(c.Check(palm, 0)) << "yaw " << yaw << ": overlap " << c.Measure(palm, palm.nodes()[0]).overlap;
  }
  // Mirrored (a left hand) matches too.
  cv::Mat left;
  cv::flip(HandMask(true), left, 0);
  EXPECT_TRUE(c.Check(MaskGraph(left, 0.3), 0));
  cv::Mat board = cv::Mat::zeros(60, 110, CV_8UC1);
  cv::rectangle(board, cv::Rect(5, 10, 90, 40), cv::Scalar(255), cv::FILLED);
  EXPECT_FALSE(c.Check(MaskGraph(board, 0), 0));
  // The overlap keeps the size: the same outline half as large again is no hand.
  cv::Mat large;
  cv::resize(HandMask(true), large, cv::Size(), 1.5, 1.5, cv::INTER_NEAREST);
  EXPECT_FALSE(c.Check(MaskGraph(large, 0.4), 0)) << "overlap " << c.Measure(MaskGraph(large, 0.4), MaskGraph(large, 0.4).nodes()[0]).overlap;
  // A finger a pixel narrower than the reference's, its tip lost, still matches.
  cv::Mat thin = HandMask(false);
  cv::rectangle(thin, cv::Rect(50, 11, 38, 8), cv::Scalar(255), cv::FILLED);
  EXPECT_TRUE(c.Check(MaskGraph(thin, 1.1), 0)) << "overlap " << c.Measure(MaskGraph(thin, 1.1), MaskGraph(thin, 1.1).nodes()[0]).overlap;
}

TEST(ConstraintTest, HandArmRelationship) {
  const std::string rel = "{type: hand_arm_relationship, gap: [-0.03, 0.2], max_offset: 0.08, max_angle_deg: 50}";
  // A forearm 0.24 m long along -y (pointing towards -y), its end at y = 0.30.
  const SurfaceNode arm = Surface({0.85, 0.42, 0.02}, kUp, Eigen::Vector3d::UnitY(), 0.24, 0.07);
  auto hand_at = [](const Eigen::Vector3d& c, const Eigen::Vector3d& axis) { return Surface(c, kUp, axis, 0.18, 0.08); };
  EXPECT_TRUE(CheckEdge(rel, arm, hand_at({0.85, 0.22, 0.0}, Eigen::Vector3d::UnitY()), false, 0));
  EXPECT_TRUE(CheckEdge(rel, arm, hand_at({0.86, 0.22, 0.0}, Eigen::Vector3d(0.5, 1, 0)), false, 0));  // a bent wrist
  EXPECT_FALSE(CheckEdge(rel, arm, hand_at({0.85, -0.10, 0.0}, Eigen::Vector3d::UnitY()), false, 0));  // too far ahead
  EXPECT_FALSE(CheckEdge(rel, arm, hand_at({1.00, 0.25, 0.0}, Eigen::Vector3d::UnitY()), false, 0));   // off to the side
  EXPECT_FALSE(CheckEdge(rel, arm, hand_at({0.85, 0.22, 0.0}, Eigen::Vector3d::UnitX()), false, 0));   // across the arm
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
  try {
    MakeConstraint(YAML::Load("{type: hand_shape, min_overlap: 0.7, max_solidity: 0.85, outline: [[0, 0], [1, 0], [1, 1], [0]]}"), "hand.yaml: h");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("hand.yaml: h: field 'outline[3]' must be [x, y]"));
  }
  EXPECT_THROW(MakeConstraint(YAML::Load("{type: hand_shape, min_overlap: 0.7, max_solidity: 0.85}"), "x"), Error);
  EXPECT_THROW(MakeConstraint(YAML::Load("{type: hand_shape, min_overlap: 1.5, max_solidity: 0.85, outline: [[0, 0], [1, 0], [1, 1], [0, 1]]}"), "x"),
               Error);
  EXPECT_THROW(MakeConstraint(YAML::Load("{type: hand_shape, min_overlap: 0.7, max_solidity: 0.85, outline: [[0, 0], [1, 0], [2, 0], [3, 0]]}"), "x"),
               Error);  // no area
  EXPECT_THROW(MakeConstraint(YAML::Load("{type: hand_arm_relationship, gap: [0, 1], max_offset: -1, max_angle_deg: 30}"), "x"),
               Error);
}

}  // namespace
}  // namespace seeksim::detector::graph
