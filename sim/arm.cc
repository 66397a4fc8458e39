#include "sim/arm.h"

#include <Eigen/Dense>
#include <cmath>

#include "sim/camera_model.h"
#include "sim/check.h"

namespace seeksim::sim {

Eigen::Isometry3d LookAtPose(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  SEEKSIM_THROW_UNLESS(eye.allFinite() && target.allFinite() && (target - eye).norm() > 1e-6,
                       "look-at pose: eye (" << eye.transpose() << ") and target (" << target.transpose() << ") must be finite and apart");
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d right = z.cross(Eigen::Vector3d::UnitZ());
  SEEKSIM_THROW_UNLESS(right.norm() > 1e-6, "look-at pose: the view from (" << eye.transpose() << ") is vertical");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = right.normalized();       // image right
  X.linear().col(1) = z.cross(X.linear().col(0));  // image down
  X.linear().col(2) = z;
  X.translation() = eye;
  return X;
}
namespace {

// Rotation error as a world-frame rotation vector taking R to R_target, or
// (free roll) the vector turning the optical axis onto the target's.
Eigen::Vector3d RotationError(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_target,
                              bool free_roll) {
  if (free_roll) {
    const Eigen::Vector3d z = R.col(2), z_target = R_target.col(2);
    const Eigen::Vector3d axis = z.cross(z_target);
    const double s = axis.norm(), c = z.dot(z_target);
    if (s < 1e-12) {
      // Aligned, or exactly opposite: any perpendicular axis turns it.
      if (c > 0) return Eigen::Vector3d::Zero();
      return Eigen::Vector3d(R.col(0) * M_PI);
    }
    return axis / s * std::atan2(s, c);
  }
  const Eigen::AngleAxisd error(R_target * R.transpose());
  return error.axis() * error.angle();
}

bool Finite(const Eigen::Isometry3d& X) { return X.matrix().allFinite(); }

}  // namespace

Arm::Arm(World& world, std::vector<std::string> joints, std::string camera)
    : world_(&world), joint_names_(std::move(joints)), camera_(std::move(camera)) {
  const mjModel& m = world.model();
  SEEKSIM_THROW_UNLESS(!joint_names_.empty(), "arm with camera '" << camera_ << "' has no joints");
  camera_id_ = world.camera_id(camera_);
  const int n = dof();
  lower_.resize(n);
  upper_.resize(n);
  for (int i = 0; i < n; ++i) {
    const int j = world.joint_id(joint_names_[i]);
    SEEKSIM_THROW_UNLESS(m.jnt_type[j] == mjJNT_HINGE || m.jnt_type[j] == mjJNT_SLIDE,
                         "arm joint '" << joint_names_[i] << "' is not a hinge or slide joint");
    qpos_adr_.push_back(m.jnt_qposadr[j]);
    dof_adr_.push_back(m.jnt_dofadr[j]);
    const int a = mj_name2id(&m, mjOBJ_ACTUATOR, joint_names_[i].c_str());
    SEEKSIM_THROW_UNLESS(a >= 0 && m.actuator_trntype[a] == mjTRN_JOINT && m.actuator_trnid[2 * a] == j,
                         "arm joint '" << joint_names_[i]
                                       << "' has no position actuator of the same name driving it");
    actuator_.push_back(a);
    const bool limited = m.jnt_limited[j];
    lower_[i] = limited ? m.jnt_range[2 * j] : -M_PI;
    upper_[i] = limited ? m.jnt_range[2 * j + 1] : M_PI;
  }
  site_ = mj_name2id(&m, mjOBJ_SITE, camera_.c_str());
  SEEKSIM_THROW_UNLESS(site_ >= 0 && m.site_bodyid[site_] == m.cam_bodyid[camera_id_],
                       "camera '" << camera_ << "' has no site of the same name in its body");
  X_site_camera_ = world.site_pose(site_).inverse() * world.camera_pose_mujoco(camera_id_) *
                   MujocoCameraToOptical();
  scratch_.reset(mj_makeData(&m));
}

Eigen::VectorXd Arm::joint_positions() const {
  Eigen::VectorXd q(dof());
  for (int i = 0; i < dof(); ++i) q[i] = world_->data().qpos[qpos_adr_[i]];
  return q;
}

void Arm::CheckJoints(const Eigen::VectorXd& q, const char* what) const {
  SEEKSIM_THROW_UNLESS(q.size() == dof(), what << ": joint vector has " << q.size()
                                               << " entries, arm has " << dof());
  for (int i = 0; i < dof(); ++i) {
    SEEKSIM_THROW_UNLESS(std::isfinite(q[i]) && q[i] >= lower_[i] - 1e-9 && q[i] <= upper_[i] + 1e-9,
                         what << ": joint '" << joint_names_[i] << "' = " << q[i]
                              << " is outside its range [" << lower_[i] << ", " << upper_[i] << "]");
  }
}

void Arm::SetJointPositions(const Eigen::VectorXd& q) {
  CheckJoints(q, "SetJointPositions");
  mjData& d = world_->data();
  for (int i = 0; i < dof(); ++i) {
    d.qpos[qpos_adr_[i]] = q[i];
    d.qvel[dof_adr_[i]] = 0;
    d.ctrl[actuator_[i]] = q[i];
  }
  world_->Forward();
}

Eigen::Isometry3d Arm::OpticalPose(const mjData& d) const {
  return PoseFromMujoco(d.site_xpos + 3 * site_, d.site_xmat + 9 * site_) * X_site_camera_;
}

Eigen::Isometry3d Arm::camera_pose() const { return OpticalPose(world_->data()); }

void Arm::ForwardKinematics(mjData& d, const Eigen::VectorXd& q) const {
  const mjModel& m = world_->model();
  for (int i = 0; i < dof(); ++i) d.qpos[qpos_adr_[i]] = q[i];
  mj_kinematics(&m, &d);
  mj_comPos(&m, &d);
}

mjData& Arm::SyncedScratch() const {
  const mjModel& m = world_->model();
  mjData& d = *scratch_;
  std::copy_n(world_->data().qpos, m.nq, d.qpos);
  std::copy_n(world_->data().mocap_pos, 3 * m.nmocap, d.mocap_pos);
  std::copy_n(world_->data().mocap_quat, 4 * m.nmocap, d.mocap_quat);
  return d;
}

Eigen::Isometry3d Arm::CameraPoseAt(const Eigen::VectorXd& q) const {
  SEEKSIM_THROW_UNLESS(q.size() == dof() && q.allFinite(),
                       "CameraPoseAt: joint vector must have " << dof() << " finite entries");
  mjData& d = SyncedScratch();
  ForwardKinematics(d, q);
  return OpticalPose(d);
}

IkResult Arm::SolveIk(const Eigen::Isometry3d& X_BC_target, const IkOptions& o) const {
  SEEKSIM_THROW_UNLESS(Finite(X_BC_target), "SolveIk: target camera pose has non-finite entries");
  SEEKSIM_THROW_UNLESS(o.max_iterations > 0 && o.restarts >= 0 && o.damping > 0 && o.max_step > 0,
                       "SolveIk: invalid options (iterations " << o.max_iterations << ", restarts "
                                                               << o.restarts << ", damping " << o.damping
                                                               << ", max_step " << o.max_step << ")");
  const mjModel& m = world_->model();
  mjData& d = SyncedScratch();

  const int n = dof();
  const int body = m.site_bodyid[site_];
  std::vector<mjtNum> jacp(3 * m.nv), jacr(3 * m.nv);
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  IkResult best;
  double best_score = INFINITY;
  const int guesses = static_cast<int>(o.initial_guesses.size());
  for (int start = 0; start <= guesses + o.restarts; ++start) {
    Eigen::VectorXd q(n);
    if (start == 0) {
      q = joint_positions().cwiseMax(lower_).cwiseMin(upper_);
    } else if (start <= guesses) {
      const Eigen::VectorXd& guess = o.initial_guesses[start - 1];
      SEEKSIM_THROW_UNLESS(guess.size() == n && guess.allFinite(), "SolveIk: initial guess " << start - 1
                                                                       << " must have " << n << " finite entries");
      q = guess.cwiseMax(lower_).cwiseMin(upper_);
    } else {
      for (int i = 0; i < n; ++i) q[i] = lower_[i] + unit(rng) * (upper_[i] - lower_[i]);
    }
    for (int it = 0; it < o.max_iterations; ++it) {
      ++best.iterations;
      ForwardKinematics(d, q);
      const Eigen::Isometry3d X = OpticalPose(d);
      const Eigen::Vector3d e_p = X_BC_target.translation() - X.translation();
      const Eigen::Vector3d e_r = RotationError(X.linear(), X_BC_target.linear(), o.free_roll);
      const double score = e_p.norm() + 0.1 * e_r.norm();
      if (score < best_score) {
        best_score = score;
        best.q = q;
        best.position_error = e_p.norm();
        best.angle_error = e_r.norm();
      }
      if (e_p.norm() < o.position_tolerance && e_r.norm() < o.angle_tolerance) {
        // Solved with this joint vector, the one that meets the tolerances (the best by score may not).
        best.q = q;
        best.position_error = e_p.norm();
        best.angle_error = e_r.norm();
        best.status = IkResult::Status::kSolved;
        best.message = "solved";
        return best;
      }
      // Jacobian of the optical frame's origin and orientation w.r.t. the arm joints.
      const Eigen::Vector3d p = X.translation();
      mj_jac(&m, &d, jacp.data(), jacr.data(), p.data(), body);
      Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, n);
      for (int i = 0; i < n; ++i) {
        for (int r = 0; r < 3; ++r) {
          J(r, i) = jacp[r * m.nv + dof_adr_[i]];
          J(3 + r, i) = jacr[r * m.nv + dof_adr_[i]];
        }
      }
      if (o.free_roll) {
        const Eigen::Vector3d z = X.linear().col(2);
        J.bottomRows<3>() = (Eigen::Matrix3d::Identity() - z * z.transpose()) * J.bottomRows<3>();
      }
      Eigen::Matrix<double, 6, 1> e;
      e << e_p, e_r;
      // Damped least squares: dq = J^T (J J^T + lambda I)^-1 e.
      const Eigen::Matrix<double, 6, 6> A =
          J * J.transpose() + o.damping * Eigen::Matrix<double, 6, 6>::Identity();
      Eigen::VectorXd dq = J.transpose() * A.ldlt().solve(e);
      const double largest = dq.cwiseAbs().maxCoeff();
      if (largest > o.max_step) dq *= o.max_step / largest;
      q = (q + dq).cwiseMax(lower_).cwiseMin(upper_);
    }
  }
  std::ostringstream os;
  os << "camera pose unreachable: best residual " << best.position_error * 1000 << " mm, "
     << best.angle_error * 180 / M_PI << " deg after " << guesses + o.restarts + 1 << " starts";
  best.message = os.str();
  return best;
}

MotionResult Arm::MoveTo(const Eigen::VectorXd& q, const MotionOptions& o) {
  CheckJoints(q, "MoveTo");
  SEEKSIM_THROW_UNLESS(o.max_joint_speed > 0 && o.timeout > 0 && o.settle_error > 0 && o.settle_velocity > 0 &&
                           o.pose_error_position >= 0 && o.pose_error_angle >= 0,
                       "MoveTo: invalid motion options (timeout " << o.timeout << ")");
  mjData& d = world_->data();
  // Servo targets ramp along the joint-space line; the arm follows in physics.
  Eigen::VectorXd start(dof());
  for (int i = 0; i < dof(); ++i) start[i] = d.ctrl[actuator_[i]];
  const Eigen::VectorXd delta = q - start;
  const double ramp = delta.cwiseAbs().maxCoeff() / o.max_joint_speed;
  MotionResult result;
  const double t0 = world_->time();
  while (world_->time() - t0 < o.timeout) {
    const double s = ramp > 0 ? std::min(1.0, (world_->time() - t0 + world_->timestep()) / ramp) : 1.0;
    for (int i = 0; i < dof(); ++i) d.ctrl[actuator_[i]] = start[i] + s * delta[i];
    world_->Step(1);
    if (s < 1.0) continue;
    double err = 0, vel = 0;
    for (int i = 0; i < dof(); ++i) {
      err = std::max(err, std::abs(d.qpos[qpos_adr_[i]] - q[i]));
      vel = std::max(vel, std::abs(d.qvel[dof_adr_[i]]));
    }
    if (err < o.settle_error && vel < o.settle_velocity) {
      result.status = MotionResult::Status::kSettled;
      break;
    }
  }
  result.duration = world_->time() - t0;
  result.q = joint_positions();
  result.X_BC_achieved = camera_pose();
  result.X_BC_reported = result.X_BC_achieved;
  if (o.pose_error_position > 0 || o.pose_error_angle > 0) {
    std::mt19937_64 rng(o.seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    const Eigen::Vector3d dp(normal(rng), normal(rng), normal(rng));
    const Eigen::Vector3d dr(normal(rng), normal(rng), normal(rng));
    // About the camera: its position off by dp, its orientation turned by rv (base-frame axes).
    // Turning about the base origin instead would add rv x (the camera's reach) to the position error.
    result.X_BC_reported.translation() += o.pose_error_position * dp;
    const Eigen::Vector3d rv = o.pose_error_angle * dr;
    if (rv.norm() > 0) {
      result.X_BC_reported.linear() = Eigen::AngleAxisd(rv.norm(), rv.normalized()).toRotationMatrix() * result.X_BC_achieved.linear();
    }
  }
  return result;
}

}  // namespace seeksim::sim
