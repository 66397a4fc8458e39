#include "planner/next_view.h"

#include <gtest/gtest.h>

#include <cmath>

#include "detector/graph/target_detector.h"
#include "sim/world.h"
#include "tests/support/baxter_view.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::planner {
namespace {
namespace graph = detector::graph;

class NextViewTest : public testing::MujocoTest {};

// The home view of the drawer cabinet with its handles taken off: the front passes everything but the
// handle, the top everything; no drawer is found, so the plan looks again at a part of the cabinet.
TEST_F(NextViewTest, PointsAtTheCabinetWhenItsHandlesAreMissing) {
  sim::World world = sim::World::FromFile(testing::ScenePath("baxter_drawer"));
  const sim::RgbdFrame frame = testing::MoveToHomeViewAndRender(
      world,
      [](sim::World& w) {
        mjModel& m = w.mutable_model();
        for (int g = 0; g < m.ngeom; ++g) {
          const char* name = mj_id2name(&m, mjOBJ_GEOM, g);
          if (name && std::string(name).starts_with("drawer_handle")) m.geom_rgba[4 * g + 3] = 0, m.geom_group[g] = 5;
        }
      },
      3);
  const graph::SceneGraph g = graph::SceneGraph::Build(frame);
  const graph::TargetDetector detector = graph::TargetDetector::Load("handle_drawer");
  ASSERT_EQ(detector.Detect(g).count(), 0u) << "with no handles there is no drawer to find";
  NextViewOptions o;
  o.min_range = 0.8;
  const Eigen::Vector3d eye = frame.X_BC.translation();
  const std::optional<NextView> next = PlanNextView(detector.target(), g, eye, o);
  ASSERT_TRUE(next.has_value());
  EXPECT_GE(next->score, 0.5);
  const Eigen::Vector3d cabinet = world.body_pose(world.body_id("drawer_cabinet")).translation();
  const Eigen::Vector2d offset = (next->look_B - cabinet).head<2>();
  EXPECT_LT(offset.norm(), 0.4) << "looks at " << next->look_B.transpose() << ", the cabinet is at " << cabinet.transpose();
  // Each eye is turned about the surface at the eye's height or raised, at least as far as the sensor needs.
  ASSERT_GE(next->eyes_B.size(), 2 * o.turns_deg.size());  // level and raised, at one or two distances
  for (const Eigen::Vector3d& e : next->eyes_B) {
    EXPECT_GE((e - next->look_B).norm(), o.min_range);
    EXPECT_TRUE(std::abs(e.z() - eye.z()) < 1e-9 || std::abs(e.z() - eye.z() - o.raise) < 1e-9) << e.transpose();
  }
  // No surface promising enough: no plan (looking again would not help).
  o.min_score = 1.01;
  EXPECT_FALSE(PlanNextView(detector.target(), g, eye, o).has_value());
}

}  // namespace
}  // namespace seeksim::planner
