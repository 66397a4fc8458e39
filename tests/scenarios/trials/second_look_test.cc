// The closed-loop second look (planner/next_view.h through DetectionExperiment): a drawer cabinet
// turned so that the Baxter's first view shows its side and top but not its handled front is found
// from a planned next view, with the real renderer, detector and planner.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "scenarios/trials/detection_experiment.h"
#include "sim/world.h"

namespace seeksim::scenarios {
namespace {

DetectionScenario TurnedDrawers(bool second_look) {
  DetectionScenario s;
  s.name = "turned_drawers";
  s.target = "handle_drawer";
  s.trials = 8;
  s.width = 320;
  s.height = 240;
  s.views = 3;
  s.second_look = second_look;
  return s;
}

// Turns the cabinet a quarter turn about z, its front towards +y (the left arm's side): from the
// arm's home view it shows its side and top.
void TurnCabinet(TargetScene& scene) {
  sim::World& world = scene.world();
  mjModel& m = world.mutable_model();
  const int cabinet = world.body_id("drawer_cabinet");
  Eigen::Quaterniond q(m.body_quat[4 * cabinet], m.body_quat[4 * cabinet + 1], m.body_quat[4 * cabinet + 2],
                       m.body_quat[4 * cabinet + 3]);
  q = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()) * q;
  m.body_quat[4 * cabinet] = q.w(), m.body_quat[4 * cabinet + 1] = q.x();
  m.body_quat[4 * cabinet + 2] = q.y(), m.body_quat[4 * cabinet + 3] = q.z();
  world.Forward();
}

TEST(SecondLookTest, FindsADrawerWhoseFirstViewShowsOnlyItsSide) {
  constexpr int kTrials = 8;
  int trial = 0;  // the trial being run
  // Without the second look: the trials whose first view finds no drawer (the front faces away from
  // the arm's home view; in some the view is drawn far enough round to show it anyway).
  DetectionExperiment once(TurnedDrawers(false));
  once.set_after_place([&](TargetScene& scene) { TurnCabinet(scene); });
  std::vector<int> side_only;
  for (trial = 0; trial < kTrials; ++trial) {
    const DetectionTrial t = once.RunDetectionTrial(trial);
    if (!t.error.empty()) continue;  // no first view beyond the sensor's minimum range
    EXPECT_EQ(t.views, 1);  // no second look
    if (t.detections == 0) side_only.push_back(trial);
  }
  ASSERT_GE(side_only.size(), 5u) << "the turned cabinet should hide its front from most first views";
  // With it, the same trials (the same draws) find the drawer within 5 cm of its top centre from a
  // planned view, and say after how many views.
  DetectionExperiment looking(TurnedDrawers(true));
  looking.set_after_place([&](TargetScene& scene) { TurnCabinet(scene); });
  int found = 0;
  for (int i : side_only) {
    trial = i;
    const DetectionTrial t = looking.RunDetectionTrial(trial);
    ASSERT_TRUE(t.error.empty()) << t.error;
    std::string messages;
    for (const std::string& m : t.messages) messages += m + "; ";
    EXPECT_LE(t.views, 3) << messages;
    if (!t.success) continue;
    ++found;
    EXPECT_GE(t.views_to_detect, 2) << messages;
    ASSERT_TRUE(t.error_mm.has_value());
    EXPECT_LT(*t.error_mm, 50);
    EXPECT_NE(messages.find("second look at surface"), std::string::npos) << messages;
  }
  EXPECT_GE(2 * found, static_cast<int>(side_only.size()) + 1)
      << "found in " << found << " of the " << side_only.size() << " trials whose first view showed no front";
}

}  // namespace
}  // namespace seeksim::scenarios
