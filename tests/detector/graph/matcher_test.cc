#include "detector/graph/matcher.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "detector/graph/drawer_detection.h"
#include "sim/arm.h"
#include "sim/check.h"
#include "sim/ground_truth.h"
#include "sim/renderer.h"
#include "sim/sensor_noise.h"
#include "tests/support/baxter_view.h"
#include "tests/support/mujoco_test.h"
#include "tests/support/order_independence.h"

namespace seeksim::detector::graph {
namespace {

using ::testing::HasSubstr;

// The Baxter moves its wrist camera (IK from the zero pose to the pose of the
// scene's "home" view, physics), then renders with the Xtion model.
struct DrawerView {
  sim::World world = sim::World::FromFile(testing::ScenePath("baxter_drawer"));
  sim::RgbdFrame frame;
  explicit DrawerView(bool with_cabinet) {
    frame = testing::MoveToHomeViewAndRender(
        world,
        [&](sim::World& w) {
          if (!with_cabinet) w.mutable_model().body_pos[3 * w.body_id("drawer_cabinet") + 1] = 5.0;
        },
        7);
  }
};

class DrawerDetectionTest : public testing::MujocoTest {};

TEST_F(DrawerDetectionTest, DetectsTheDrawerAndItsHandleClosedLoop) {
  DrawerView view(true);
  const TargetTemplates target = TargetTemplates::Load(ShippedTemplatePath("handle_drawer"));
  const SceneGraph graph = SceneGraph::Build(view.frame);
  const MatchResult match = MatchTemplates(target, graph, FileOrder(target));
  const std::vector<DrawerDetection> drawers = DescribeDrawers(target, graph, match);
  ASSERT_EQ(drawers.size(), 1u);
  const DrawerDetection& d = drawers[0];
  // Ground truth, for scoring only.
  const sim::World& w = view.world;
  const Eigen::Vector3d top_centre = w.site_pose(w.site_id("drawer_top_center")).translation();
  const Eigen::Matrix3d R_cabinet = w.body_pose(w.body_id("drawer_cabinet")).linear();
  EXPECT_LT((d.X_BD.translation() - top_centre).norm(), 0.02);
  // The front faces the robot: -x of the cabinet frame.
  const double angle = std::acos(std::clamp(d.front_normal_B.dot(-R_cabinet.col(0)), -1.0, 1.0));
  EXPECT_LT(angle * 180 / M_PI, 5.0);
  ASSERT_TRUE(d.handle_B.has_value());
  double nearest = 1e9;
  for (int k = 0; k < 3; ++k) {
    const int g = w.geom_id("drawer_handle_" + std::to_string(k));
    nearest = std::min(nearest, (*d.handle_B - Eigen::Map<const Eigen::Vector3d>(w.data().geom_xpos + 3 * g)).norm());
  }
  const SurfaceNode& front = graph.nodes()[d.front];
  EXPECT_LT(nearest, 0.02) << "handle at " << d.handle_B->transpose() << " on front centred " << front.centre_B.transpose()
                           << " (" << front.extent1 << " x " << front.extent2 << ")";
}

TEST_F(DrawerDetectionTest, BackgroundYieldsNoDrawer) {
  DrawerView view(false);
  const TargetTemplates target = TargetTemplates::Load(ShippedTemplatePath("handle_drawer"));
  const SceneGraph graph = SceneGraph::Build(view.frame);
  EXPECT_GT(graph.size(), 2);
  const MatchResult match = MatchTemplates(target, graph, FileOrder(target));
  EXPECT_TRUE(DescribeDrawers(target, graph, match).empty());
}

TEST_F(DrawerDetectionTest, FinalMatchesDoNotDependOnTheOrder) {
  DrawerView view(true);
  testing::ExpectMatchesIndependentOfOrder(TargetTemplates::Load(ShippedTemplatePath("handle_drawer")),
                                           SceneGraph::Build(view.frame), 40, 3);
}

TEST(TemplateGraphTest, ShippedTemplateHasTableIsSevenConstraints) {
  const TargetTemplates t = TargetTemplates::Load(ShippedTemplatePath("handle_drawer"));
  EXPECT_EQ(t.target, "handle_drawer");
  ASSERT_EQ(t.constraints.size(), 7u);
  EXPECT_EQ(t.constraints[4].name, "has_handle(front)");
  EXPECT_EQ(t.constraints[6].name, "convex_box(top,front)");
  EXPECT_THROW(MatchTemplates(t, SceneGraph::FromParts({}, {}), {0, 1, 2}), Error);
}

TEST(TemplateGraphTest, ErrorsNameTheFileAndField) {
  auto error = [](const std::string& yaml) {
    try {
      TargetTemplates::Parse(yaml, "bad.yaml");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(error("target: x\nnodes: {}\n"), HasSubstr("bad.yaml: field 'nodes' must be a non-empty map"));
  EXPECT_THAT(error("target: x\nnodes: {a: {constraints: [{type: size, length: [1, 2]}]}}\ntemplates: [{nodes: [a]}]\n"),
              HasSubstr("bad.yaml: nodes.a.constraints[0]: field 'width' is missing"));
  EXPECT_THAT(error("target: x\nnodes: {a: {constraints: []}}\ntemplates: [{nodes: [b]}]\n"),
              HasSubstr("names unknown node 'b'"));
  EXPECT_THAT(error("target: [unclosed"), HasSubstr("bad.yaml: not valid YAML"));
  EXPECT_THAT(error("target: x\nnodes: {a: {constraints: [{type: convex_box, min_shared_boundary: 1, tolerance: 1}]}}\ntemplates: [{nodes: [a]}]\n"),
              HasSubstr("is an edge constraint"));
  // The bad templates of issue 18: each is refused, naming the field and the value.
  const std::string two = "target: x\nnodes:\n  a: {constraints: []}\n  b: {constraints: []}\n";
  EXPECT_THAT(error(two + "templates: [{nodes: [a, b], edges: [[a, a]]}]\n"),
              HasSubstr("bad.yaml: templates[0]: field 'edges[0]' = [a, a] joins a node to itself"));
  EXPECT_THAT(error(two + "templates: [{nodes: [a], edges: [[a, b]]}]\n"),
              HasSubstr("joins node 'b', which is not in this template's nodes"));
  EXPECT_THAT(error(two + "templates: [{nodes: [a, b, a]}]\n"), HasSubstr("bad.yaml: templates[0]: field 'nodes[2]' lists node 'a' twice"));
  EXPECT_THAT(error(two + "templates: [{nodes: [a, b], edges: [[a, ghost]]}]\n"),
              HasSubstr("names unknown node 'ghost' (nodes: a, b)"));
  EXPECT_THAT(error("target: x\ntarget: y\nnodes: {a: {constraints: []}}\ntemplates: [{nodes: [a]}]\n"),
              HasSubstr("bad.yaml: field 'target' appears twice"));
  EXPECT_THAT(error(two + "templates: [{nodes: [a]}]\ncomment: 1\n"), HasSubstr("bad.yaml: unknown field 'comment'"));
  EXPECT_THAT(error("target: x\nnodes: {a: {constraints: [{type: orientation, direction: up, max_angle_deg: -5}]}}\n"
                    "templates: [{nodes: [a]}]\n"),
              HasSubstr("bad.yaml: nodes.a.constraints[0]: field 'max_angle_deg' = -5 must be in (0, 90]"));
  EXPECT_THAT(error("target: x\nnodes: {a: {constraints: [{type: size, length: [0.1, 0.2], width: [0.1, 0.2], lenght: 3}]}}\n"
                    "templates: [{nodes: [a]}]\n"),
              HasSubstr("unknown field 'lenght'"));
  EXPECT_THAT(error("target: x\nnodes: {a: {constraints: [{type: size, length: [-0.1, 0.2], width: [0.1, 0.2]}]}}\n"
                    "templates: [{nodes: [a]}]\n"),
              HasSubstr("field 'length' = [-0.1, 0.2] must not be negative"));
  try {
    TargetTemplates::Load("/dev/zero");  // a device is never read (it would be read forever)
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("template file '/dev/zero' is not a regular file"));
  }
  EXPECT_EQ(TemplatePath("/no/such.yaml"), "/no/such.yaml");  // a path is kept as given
  try {
    TemplatePath("drawer");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown target 'drawer' (shipped: box, cupboard_door, handle_drawer, microwave, pointing_hand"));
  }
  try {
    TargetTemplates::Load("/no/such/template.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("template file '/no/such/template.yaml': no such file"));
  }
}

}  // namespace
}  // namespace seeksim::detector::graph
