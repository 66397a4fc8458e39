// The pointing-hand tracker on the Baxter's home view of the kitchen: the
// first frame is searched whole, the next ones inside a full-resolution region
// around the hand; when the hand is gone it searches the whole frame again.

#include "detector/graph/pointing_tracker.h"

#include <gtest/gtest.h>

#include "sim/check.h"
#include "tests/support/baxter_view.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::detector::graph {
namespace {

class PointingTrackerTest : public testing::MujocoTest {};

sim::RgbdFrame HomeView(sim::World& world, bool with_hand, std::uint64_t seed) {
  return testing::MoveToHomeViewAndRender(
      world,
      [&](sim::World& w) {
        w.data().qpos[w.model().jnt_qposadr[w.joint_id("hand_wrist")]] = 0.25;
        if (!with_hand) w.data().mocap_pos[3 * w.model().body_mocapid[w.body_id("hand_arm")] + 1] = 6.0;
      },
      seed);
}

TEST_F(PointingTrackerTest, SearchesTheFrameThenTracksARegionAndSearchesAgainWhenLost) {
  sim::World world = sim::World::FromFile(testing::ScenePath("baxter_pointing"));
  PointingTrackerOptions options;
  options.max_lost_frames = 1;
  PointingTracker tracker(TargetDetector::Load("pointing_hand"), options);
  // Noise seeds whose whole-frame search finds the hand on the 2x grid.
  const sim::RgbdFrame seen = HomeView(world, true, 2);
  const TrackedPointing first = tracker.Update(seen);
  EXPECT_FALSE(first.tracking);
  ASSERT_TRUE(first.detection.has_value());

  const TrackedPointing second = tracker.Update(HomeView(world, true, 5));
  EXPECT_TRUE(second.tracking);
  EXPECT_LT(second.roi.area(), seen.width() * seen.height() / 2);
  ASSERT_TRUE(second.detection.has_value());
  // Ground truth, for scoring only.
  const Eigen::Vector3d tip = world.site_pose(world.site_id("hand_fingertip")).translation();
  const Eigen::Vector3d forearm = world.body_pose(world.body_id("hand_arm")).linear().col(0);
  EXPECT_LT((second.detection->fingertip_B - tip).norm(), 0.02);
  EXPECT_GT(second.detection->direction_B.dot(forearm), std::cos(5 * M_PI / 180));
  const auto uv = seen.intrinsics.Project(seen.X_BC.inverse() * tip);
  ASSERT_TRUE(uv.has_value());
  EXPECT_TRUE(second.roi.contains(cv::Point(static_cast<int>(uv->x()), static_cast<int>(uv->y()))));

  // The hand leaves: the region is kept for max_lost_frames, then the whole frame is searched.
  const sim::RgbdFrame empty = HomeView(world, false, 3);
  EXPECT_TRUE(tracker.Update(empty).tracking);
  EXPECT_TRUE(tracker.Update(empty).tracking);
  const TrackedPointing searched = tracker.Update(empty);
  EXPECT_FALSE(searched.tracking);
  EXPECT_FALSE(searched.detection.has_value());
}

// A detection whose direction turned by more than max_turn_deg since the track's last is none (a
// hand paired with the wrong arm points back along it); once the track is lost the gate opens again.
// With a gate far finer than the noise, the next frame's detection of the same still hand is refused.
TEST_F(PointingTrackerTest, ADetectionThatTurnedFurtherThanTheGateSinceTheLastOneIsNone) {
  sim::World world = sim::World::FromFile(testing::ScenePath("baxter_pointing"));
  PointingTrackerOptions options;
  options.max_lost_frames = 1;
  options.max_turn_deg = 1e-4;
  PointingTracker tracker(TargetDetector::Load("pointing_hand"), options);
  const TrackedPointing first = tracker.Update(HomeView(world, true, 2));
  ASSERT_TRUE(first.detection.has_value());
  const TrackedPointing second = tracker.Update(HomeView(world, true, 5));
  EXPECT_TRUE(second.tracking);
  EXPECT_FALSE(second.detection.has_value());  // the noise turned it by more than 1e-4 degrees
  EXPECT_FALSE(tracker.Update(HomeView(world, true, 6)).detection.has_value());
  // Lost for more than max_lost_frames: the whole frame is searched, with no track to continue.
  const TrackedPointing again = tracker.Update(HomeView(world, true, 2));
  EXPECT_FALSE(again.tracking);
  EXPECT_TRUE(again.detection.has_value());
}

TEST_F(PointingTrackerTest, BadOptionsAndEmptyFramesAreErrors) {
  PointingTrackerOptions bad;
  bad.margin_px = -1;
  EXPECT_THROW(PointingTracker(TargetDetector::Load("pointing_hand"), bad), Error);
  PointingTracker tracker(TargetDetector::Load("pointing_hand"));
  EXPECT_THROW(tracker.Update(sim::RgbdFrame{}), Error);
  EXPECT_NO_THROW(PointingTrackerOptions{}.Validate());
  PointingTrackerOptions coarse;
  coarse.retry_angular_threshold_deg = coarse.search.angular_threshold_deg;  // a retry must be finer
  EXPECT_THROW(coarse.Validate(), Error);
  PointingTrackerOptions no_turn;
  no_turn.max_turn_deg = 0;
  EXPECT_THROW(no_turn.Validate(), Error);
}

}  // namespace
}  // namespace seeksim::detector::graph
