#pragma once
// sim::Arm: a named chain of hinge/slide joints in a World with a camera at
// its end (an MJCF camera and a site of the same name in the same frame).
//
// Inverse kinematics: damped least squares on MuJoCo's site Jacobians, joint
// limits enforced by projection, seeded random restarts. Unreachable targets
// are a result status, never an exception. Motion: joint targets through the
// joints' position actuators (same names as the joints), with the
// controller's gravity compensation, stepped in physics until settled or a
// timeout. The camera pose the renderer sees is whatever physics achieved.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "sim/world.h"

namespace seeksim::sim {

struct IkOptions {
  int max_iterations = 300;
  double damping = 1e-3;             // DLS lambda^2 scale, rad/m mixed units
  double max_step = 0.2;             // rad per iteration, largest joint change
  double position_tolerance = 1e-4;  // m
  double angle_tolerance = 1e-3;     // rad
  // Ignore rotation about the optical axis (5-axis arms looking at a point).
  bool free_roll = false;
  // Starting points tried after the current joints and before random ones
  // (e.g. a home configuration known to reach the workspace well).
  std::vector<Eigen::VectorXd> initial_guesses;
  int restarts = 12;  // extra random starts within joint limits after those
  std::uint64_t seed = 1;
};

struct IkResult {
  enum class Status { kSolved, kUnreachable };
  Status status = Status::kUnreachable;
  Eigen::VectorXd q;             // best joint vector found (joint order of the arm)
  double position_error = 0;     // m, of the best solution
  double angle_error = 0;        // rad, of the best solution (optical axis only if free_roll)
  int iterations = 0;            // over all starts
  std::string message;
  bool solved() const { return status == Status::kSolved; }
};

struct MotionOptions {
  // The servo targets move from the current joints to the goal along a
  // straight line in joint space at this speed for the joint that moves most
  // (Baxter's arm joints are rated 1.5-4 rad/s; 1 rad/s is a cautious default).
  double max_joint_speed = 1.0;    // rad/s (m/s for slide joints)
  double timeout = 10.0;           // s of simulated time
  double settle_error = 2e-5;      // rad (or m), |q - target| to count as settled
  double settle_velocity = 1e-3;   // rad/s
  // Injected pose error (seed 001: limited precision of arm movement): the
  // reported camera pose differs from the achieved one by a random rigid
  // motion about the camera: its position by these per-axis standard
  // deviations, its orientation by a turn of this per-axis deviation.
  // 0 = exact.
  double pose_error_position = 0;  // m
  double pose_error_angle = 0;     // rad
  std::uint64_t seed = 1;
};

struct MotionResult {
  enum class Status { kSettled, kTimeout };
  Status status = Status::kTimeout;
  double duration = 0;                  // simulated seconds spent
  Eigen::VectorXd q;                    // joints after motion
  Eigen::Isometry3d X_BC_achieved;      // true optical camera pose after physics
  Eigen::Isometry3d X_BC_reported;      // what the robot believes (achieved + injected error)
  bool settled() const { return status == Status::kSettled; }
};

// Optical-frame camera pose at `eye` looking at `target`, image right horizontal (image up near world
// up). Throws when eye and target coincide or the view is vertical.
Eigen::Isometry3d LookAtPose(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);

class Arm {
 public:
  // Throws on unknown joints, a camera without a site of the same name, a
  // joint without a position actuator of the same name, or non-hinge/slide joints.
  Arm(World& world, std::vector<std::string> joints, std::string camera);

  const std::vector<std::string>& joint_names() const { return joint_names_; }
  const std::string& camera() const { return camera_; }
  int dof() const { return static_cast<int>(joint_names_.size()); }
  Eigen::VectorXd lower_limits() const { return lower_; }
  Eigen::VectorXd upper_limits() const { return upper_; }

  Eigen::VectorXd joint_positions() const;
  // Sets joint positions kinematically (and actuator targets), runs mj_forward.
  void SetJointPositions(const Eigen::VectorXd& q);
  // Optical-frame camera pose in the base frame, current state.
  Eigen::Isometry3d camera_pose() const;
  // Optical camera pose the joint vector q would give (forward kinematics; world state untouched).
  Eigen::Isometry3d CameraPoseAt(const Eigen::VectorXd& q) const;

  // Joints that put the optical camera frame at X_BC_target. Starts from the
  // current joints, then seeded random restarts. Throws only on a non-finite target.
  IkResult SolveIk(const Eigen::Isometry3d& X_BC_target, const IkOptions& options = {}) const;

  // Drives the actuators to q and steps physics until settled or timeout.
  // Throws on a q of the wrong size, non-finite, or outside the joint limits.
  MotionResult MoveTo(const Eigen::VectorXd& q, const MotionOptions& options = {});

 private:
  // The scratch data with the world's current joint and mocap state copied in.
  mjData& SyncedScratch() const;
  void ForwardKinematics(mjData& d, const Eigen::VectorXd& q) const;
  Eigen::Isometry3d OpticalPose(const mjData& d) const;
  void CheckJoints(const Eigen::VectorXd& q, const char* what) const;

  World* world_;
  std::vector<std::string> joint_names_;
  std::string camera_;
  int site_ = -1;
  int camera_id_ = -1;
  std::vector<int> qpos_adr_, dof_adr_, actuator_;
  Eigen::VectorXd lower_, upper_;
  Eigen::Isometry3d X_site_camera_;  // optical frame in the site frame
  MjDataPtr scratch_;                // for IK / FK without touching the world
};

}  // namespace seeksim::sim
