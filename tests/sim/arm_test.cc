#include "sim/arm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/check.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::sim {
namespace {

struct ArmCase {
  std::string scene;
  std::vector<std::string> joints;
  std::string camera;
};

const ArmCase kBaxterLeft{"baxter_drawer",
                          {"left_s0", "left_s1", "left_e0", "left_e1", "left_w0", "left_w1", "left_w2"},
                          "left_wrist_camera"};
const ArmCase kSt12{"st12_green_box",
                    {"st12_waist", "st12_shoulder", "st12_elbow", "st12_wrist_pitch", "st12_wrist_roll"},
                    "st12_hand_camera"};

double AngleBetween(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

class ArmTest : public testing::MujocoTest, public ::testing::WithParamInterface<ArmCase> {};

// Reachable targets by construction: forward kinematics of random joint
// vectors (kept 15% inside the limits). After IK and physics the achieved
// camera pose is within 1 mm and 0.5 degrees.
TEST_P(ArmTest, ReachesReachableCameraPosesAfterPhysicsSettles) {
  World world = World::FromFile(testing::ScenePath(GetParam().scene));
  world.Reset("home");
  Arm arm(world, GetParam().joints, GetParam().camera);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.15, 0.85);
  for (int trial = 0; trial < 4; ++trial) {
    Eigen::VectorXd q(arm.dof());
    for (int i = 0; i < arm.dof(); ++i) {
      q[i] = arm.lower_limits()[i] + unit(rng) * (arm.upper_limits()[i] - arm.lower_limits()[i]);
    }
    const Eigen::Isometry3d target = arm.CameraPoseAt(q);
    const IkResult ik = arm.SolveIk(target);
    ASSERT_TRUE(ik.solved()) << "trial " << trial << ": " << ik.message;
    // The joint vector returned is the one that met the tolerances, and its errors are its own.
    const Eigen::Isometry3d at_q = arm.CameraPoseAt(ik.q);
    EXPECT_LT((at_q.translation() - target.translation()).norm(), IkOptions().position_tolerance) << trial;
    EXPECT_NEAR((at_q.translation() - target.translation()).norm(), ik.position_error, 1e-9) << trial;
    const Eigen::VectorXd before = arm.joint_positions();
    const MotionResult motion = arm.MoveTo(ik.q);
    ASSERT_TRUE(motion.settled()) << "trial " << trial << " after " << motion.duration << " s";
    // The move takes at least the time the speed limit implies.
    EXPECT_GE(motion.duration + 1e-9, (ik.q - before).cwiseAbs().maxCoeff() / MotionOptions().max_joint_speed);
    EXPECT_LT((motion.X_BC_achieved.translation() - target.translation()).norm(), 0.001) << trial;
    EXPECT_LT(AngleBetween(motion.X_BC_achieved, target) * 180 / M_PI, 0.5) << trial;
    // The pose the arm reports is the pose physics achieved (no injected error).
    EXPECT_TRUE(motion.X_BC_reported.isApprox(motion.X_BC_achieved));
    EXPECT_TRUE(arm.camera_pose().isApprox(motion.X_BC_achieved));
  }
}

TEST_P(ArmTest, UnreachablePoseIsReportedNotHidden) {
  World world = World::FromFile(testing::ScenePath(GetParam().scene));
  world.Reset("home");
  Arm arm(world, GetParam().joints, GetParam().camera);
  Eigen::Isometry3d far = arm.camera_pose();
  far.translation() += Eigen::Vector3d(4.0, 0, 0);
  IkOptions fast;
  fast.restarts = 3;
  const IkResult ik = arm.SolveIk(far, fast);
  EXPECT_FALSE(ik.solved());
  EXPECT_NE(ik.message.find("unreachable"), std::string::npos) << ik.message;
  EXPECT_GT(ik.position_error, 2.0);
  EXPECT_EQ(ik.q.size(), arm.dof());
}

TEST_P(ArmTest, NonFiniteTargetsAndJointsAreErrors) {
  World world = World::FromFile(testing::ScenePath(GetParam().scene));
  Arm arm(world, GetParam().joints, GetParam().camera);
  Eigen::Isometry3d bad = arm.camera_pose();
  bad.translation().x() = NAN;
  EXPECT_THROW(arm.SolveIk(bad), Error);
  Eigen::VectorXd q = arm.joint_positions();
  q[0] = NAN;
  EXPECT_THROW(arm.MoveTo(q), Error);
  q = arm.upper_limits();
  q[1] += 0.5;
  EXPECT_THROW(arm.MoveTo(q), Error);
  EXPECT_THROW(arm.MoveTo(Eigen::VectorXd::Zero(2)), Error);
}

TEST_P(ArmTest, InjectedPoseErrorChangesOnlyTheReportedPose) {
  World world = World::FromFile(testing::ScenePath(GetParam().scene));
  world.Reset("home");
  Arm arm(world, GetParam().joints, GetParam().camera);
  MotionOptions noisy;
  noisy.pose_error_position = 0.01;
  noisy.pose_error_angle = 0.01;
  noisy.seed = 4;
  const Eigen::VectorXd q = arm.joint_positions();
  const MotionResult m = arm.MoveTo(q, noisy);
  const double moved = (m.X_BC_reported.translation() - m.X_BC_achieved.translation()).norm();
  EXPECT_GT(moved, 0.001);
  EXPECT_LT(moved, 0.06);
  EXPECT_LT((m.X_BC_achieved.translation() - arm.CameraPoseAt(q).translation()).norm(), 0.001);
  // Same seed, same error.
  const MotionResult again = arm.MoveTo(q, noisy);
  EXPECT_TRUE(again.X_BC_reported.isApprox(m.X_BC_reported, 1e-6));
}

TEST_P(ArmTest, PoseErrorIsAboutTheCameraWithTheStatedSigmas) {
  World world = World::FromFile(testing::ScenePath(GetParam().scene));
  world.Reset("home");
  Arm arm(world, GetParam().joints, GetParam().camera);
  const Eigen::VectorXd q = arm.joint_positions();
  // An angle error alone turns the camera where it stands: the position it reports is the true one.
  MotionOptions turned;
  turned.pose_error_angle = 0.01;
  const MotionResult t = arm.MoveTo(q, turned);
  EXPECT_LT((t.X_BC_reported.translation() - t.X_BC_achieved.translation()).norm(), 1e-9);
  EXPECT_GT(Eigen::AngleAxisd(t.X_BC_reported.linear() * t.X_BC_achieved.linear().transpose()).angle(), 1e-4);
  // A position error alone: the orientation is the true one, and over many moves each axis's error
  // has the stated sigma.
  MotionOptions shifted;
  shifted.pose_error_position = 0.002;
  Eigen::Vector3d sum_sq = Eigen::Vector3d::Zero();
  const int moves = 200;
  for (int i = 0; i < moves; ++i) {
    shifted.seed = 100 + i;
    const MotionResult s = arm.MoveTo(q, shifted);
    ASSERT_TRUE(s.X_BC_reported.linear().isApprox(s.X_BC_achieved.linear(), 1e-12));
    sum_sq += (s.X_BC_reported.translation() - s.X_BC_achieved.translation()).cwiseAbs2();
  }
  const Eigen::Vector3d sigma = (sum_sq / moves).cwiseSqrt();
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(sigma[k], 0.002, 0.0004) << "axis " << k;
}

INSTANTIATE_TEST_SUITE_P(BothArms, ArmTest, ::testing::Values(kBaxterLeft, kSt12),
                         [](const auto& info) { return info.param.scene == "st12_green_box" ? "St12" : "BaxterLeft"; });

class St12ViewTest : public testing::MujocoTest {};

TEST_F(St12ViewTest, LooksStraightDownAcrossTheWorkspaceWithFreeRoll) {
  World world = World::FromFile(testing::ScenePath("st12_green_box"));
  world.Reset("home");
  Arm arm(world, kSt12.joints, kSt12.camera);
  for (const Eigen::Vector3d& eye : {Eigen::Vector3d(0.57, 0.57, 0.25), Eigen::Vector3d(-0.285, 0.285, 0.8),
                                     Eigen::Vector3d(0.3, -0.5, 0.4)}) {
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() = eye;
    // Optical z down, any roll.
    target.linear() << 0, -1, 0, -1, 0, 0, 0, 0, -1;
    IkOptions options;
    options.free_roll = true;
    const IkResult ik = arm.SolveIk(target, options);
    ASSERT_TRUE(ik.solved()) << eye.transpose() << ": " << ik.message;
    const MotionResult m = arm.MoveTo(ik.q);
    ASSERT_TRUE(m.settled());
    EXPECT_LT((m.X_BC_achieved.translation() - eye).norm(), 0.001) << eye.transpose();
    const double tilt = std::acos(-m.X_BC_achieved.linear().col(2).z()) * 180 / M_PI;
    EXPECT_LT(tilt, 0.5) << eye.transpose();
  }
}

}  // namespace
}  // namespace seeksim::sim
