#include "scenarios/setup/hand_trajectory.h"

#include <gtest/gtest.h>

#include "scenarios/experiments/scene_catalog.h"
#include "sim/check.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::scenarios {
namespace {

HandKeyframe At(double t, double x, double heading_deg) {
  HandKeyframe k;
  k.t = t;
  k.pose.wrist_B = Eigen::Vector3d(x, 0.3, 0.0);
  k.pose.heading = heading_deg * M_PI / 180;
  return k;
}

TEST(HandTrajectoryTest, MinimumJerkPassesThroughTheKeyframesAtRest) {
  const HandTrajectory tr({At(1, 0.8, -90), At(3, 1.2, -60)});
  EXPECT_NEAR(tr.At(0).wrist_B.x(), 0.8, 1e-12);  // before the first keyframe: held
  EXPECT_NEAR(tr.At(1).wrist_B.x(), 0.8, 1e-12);
  EXPECT_NEAR(tr.At(2).wrist_B.x(), 1.0, 1e-12);  // halfway in time is halfway in space (symmetric profile)
  EXPECT_NEAR(tr.At(3).heading, -M_PI / 3, 1e-12);
  EXPECT_NEAR(tr.At(9).wrist_B.x(), 1.2, 1e-12);  // after the last: held
  // At rest at both ends: the finite-difference speed is tiny next to the mean speed 0.2 m/s.
  const double h = 1e-4;
  EXPECT_LT(std::abs(tr.At(1 + h).wrist_B.x() - tr.At(1).wrist_B.x()) / h, 1e-5);
  EXPECT_LT(std::abs(tr.At(3).wrist_B.x() - tr.At(3 - h).wrist_B.x()) / h, 1e-5);
  // The peak speed is 15/8 of the mean (the minimum-jerk profile).
  EXPECT_NEAR((tr.At(2 + h).wrist_B.x() - tr.At(2 - h).wrist_B.x()) / (2 * h), 0.2 * 15 / 8, 1e-6);
}

TEST(HandTrajectoryTest, HeadingsTurnTheShortWay) {
  const HandTrajectory tr({At(0, 1, 170), At(1, 1, -170)});
  EXPECT_NEAR(std::remainder(tr.At(0.5).heading - M_PI, 2 * M_PI), 0.0, 1e-9);  // through 180, not through 0
}

TEST(HandTrajectoryTest, KeyframesMustMoveForwardInTime) {
  EXPECT_THROW(HandTrajectory({}), Error);
  EXPECT_THROW(HandTrajectory({At(1, 1, 0), At(1, 1, 0)}), Error);
  EXPECT_THROW(HandTrajectory({At(-1, 1, 0)}), Error);
}

class HandAimTest : public testing::MujocoTest {};

TEST_F(HandAimTest, PointAtPutsTheObjectOnTheFingertipRay) {
  sim::World world = LoadScene(ResolveScene("baxter_pointing"));
  HandRig rig(world);
  const Eigen::Vector3d mug(1.17, -0.16, -0.13);
  const YAML::Node keyframes = YAML::Load(
      "[{t: 0, wrist: [1.2, 0.38, 0.04], wrist_deg: 14, point_at: mug}, {t: 2, point_at: [0.6, 0.05, -0.18], finger_deg: 5}]");
  const HandTrajectory tr = HandTrajectory::FromYaml(keyframes, "test.yaml: hand.keyframes", rig,
                                                     [&](const std::string& name) {
                                                       SEEKSIM_THROW_UNLESS(name == "mug", "no object " << name);
                                                       return mug;
                                                     });
  ASSERT_EQ(tr.keyframes().size(), 2u);
  for (const auto& [t, target] : {std::pair{0.0, mug}, std::pair{2.0, Eigen::Vector3d(0.6, 0.05, -0.18)}}) {
    rig.Apply(tr.At(t));
    const PointingTruth truth = rig.Truth();
    const Eigen::Vector3d d = target - truth.fingertip_B;
    EXPECT_LT((d - d.dot(truth.direction_B) * truth.direction_B).norm(), 1e-3) << "t " << t;
    EXPECT_GT(d.dot(truth.direction_B), 0);
  }
  EXPECT_NEAR(tr.keyframes()[1].pose.wrist, 14 * M_PI / 180, 1e-12);  // kept from the first keyframe
  EXPECT_NEAR(tr.keyframes()[1].pose.finger, 5 * M_PI / 180, 1e-12);
  // Errors name the keyframe and the field.
  const auto error = [&](const char* yaml) -> std::string {
    try {
      HandTrajectory::FromYaml(YAML::Load(yaml), "test.yaml: hand.keyframes", rig, [](const std::string& n) -> Eigen::Vector3d {
        SEEKSIM_THROW("no object '" << n << "'");
      });
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error("[{t: 0, point_at: kettle}]").find("hand.keyframes[0]: field 'point_at' = 'kettle'"), std::string::npos);
  EXPECT_NE(error("[{t: 0}, {t: 0}]").find("not after keyframe 0"), std::string::npos);
  EXPECT_NE(error("[{t: 0, wrist_deg: 80}]").find("hand.keyframes[0]: field 'wrist_deg' = 80"), std::string::npos);
  EXPECT_NE(error("[{t: 0, heading_deg: 10, point_at: [1, 0, 0]}]").find("exclude each other"), std::string::npos);
  EXPECT_NE(error("[{t: 0, speed: 2}]").find("unknown field 'speed'"), std::string::npos);
}

}  // namespace
}  // namespace seeksim::scenarios
