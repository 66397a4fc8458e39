// Closed loop for seed 000's second target: the Baxter moves its wrist camera
// to watch the pointing hand over the kitchen table, renders with the Xtion
// model, and the pointing-hand templates find the fingertip and the arm's
// direction; a frame without the hand yields nothing.

#include "detector/graph/pointing_detection.h"

#include <gtest/gtest.h>

#include <random>

#include "detector/graph/target_detector.h"
#include "tests/support/baxter_view.h"
#include "tests/support/mujoco_test.h"
#include "tests/support/order_independence.h"

namespace seeksim::detector::graph {
namespace {

struct PointingView {
  sim::World world = sim::World::FromFile(testing::ScenePath("baxter_pointing"));
  sim::RgbdFrame frame;
  explicit PointingView(bool with_hand, int width = 640, int height = 480) {
    frame = testing::MoveToHomeViewAndRender(
        world,
        [&](sim::World& w) {
          // The scene's hand pose (a mocap body, kept by Reset) with the keyframe's wrist angle.
          w.data().qpos[w.model().jnt_qposadr[w.joint_id("hand_wrist")]] = 0.25;
          if (!with_hand) w.data().mocap_pos[3 * w.model().body_mocapid[w.body_id("hand_arm")] + 1] = 6.0;
        },
        11, width, height);
  }
};

class PointingDetectionTest : public testing::MujocoTest {};

TEST_F(PointingDetectionTest, FindsTheFingertipAndTheArmDirectionClosedLoop) {
  PointingView view(true);
  const SceneGraph g = SceneGraph::Build(view.frame);
  const TargetDetector detector = TargetDetector::Load("pointing_hand");
  const GraphDetections found = detector.Detect(g);
  ASSERT_EQ(found.pointing.size(), 1u);
  const PointingDetection& d = found.pointing[0];
  // Ground truth, for scoring only.
  const Eigen::Vector3d tip = view.world.site_pose(view.world.site_id("hand_fingertip")).translation();
  const Eigen::Vector3d forearm = view.world.body_pose(view.world.body_id("hand_arm")).linear().col(0);
  EXPECT_LT((d.fingertip_B - tip).norm(), 0.02) << "fingertip " << d.fingertip_B.transpose() << " true " << tip.transpose();
  EXPECT_GT(d.direction_B.dot(forearm), std::cos(10 * M_PI / 180)) << d.direction_B.transpose();
}

// The segmentation's pixel sizes are for a 640-pixel-wide frame and scale with the frame: the same
// view at half and at twice the resolution is segmented on a grid of the same size and the hand is
// found at each (before the scaling, a 320x240 frame's 160x120 grid broke the finger off the palm).
TEST_F(PointingDetectionTest, FindsTheHandAtHalfAndTwiceTheResolution) {
  const TargetDetector detector = TargetDetector::Load("pointing_hand");
  for (const cv::Size size : {cv::Size(320, 240), cv::Size(1280, 960)}) {
    PointingView view(true, size.width, size.height);
    const SceneGraph g = SceneGraph::Build(view.frame);
    EXPECT_EQ(g.labels().size(), cv::Size(320, 240)) << size;
    EXPECT_EQ(g.grid_step() * 320, size.width);
    const GraphDetections found = detector.Detect(g);
    ASSERT_EQ(found.pointing.size(), 1u) << size;
    const Eigen::Vector3d tip = view.world.site_pose(view.world.site_id("hand_fingertip")).translation();
    EXPECT_LT((found.pointing[0].fingertip_B - tip).norm(), 0.03) << size;
  }
}

TEST_F(PointingDetectionTest, NoHandNoDetection) {
  PointingView view(false);
  EXPECT_EQ(TargetDetector::Load("pointing_hand").Detect(SceneGraph::Build(view.frame)).count(), 0u);
}

TEST_F(PointingDetectionTest, FinalMatchesDoNotDependOnTheOrder) {
  PointingView view(true);
  testing::ExpectMatchesIndependentOfOrder(TargetTemplates::Load(ShippedTemplatePath("pointing_hand")),
                                           SceneGraph::Build(view.frame), 30, 3);
}

TEST(PointingTemplateTest, ShippedTemplateHasTableIIsSixConstraints) {
  const TargetTemplates t = TargetTemplates::Load(ShippedTemplatePath("pointing_hand"));
  std::vector<std::string> names;
  for (const TemplateConstraint& c : t.constraints) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"size(arm)", "location(arm)", "location(hand)", "size(hand)", "hand_shape(hand)",
                                             "hand_arm_relationship(arm,hand)"}));
}

}  // namespace
}  // namespace seeksim::detector::graph
