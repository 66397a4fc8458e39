#include "scenarios/setup/hand_rig.h"

#include <cmath>
#include <tuple>

#include "sim/check.h"

namespace seeksim::scenarios {

namespace {
// The rig's forearm body; a scene without it cannot host an interaction.
int HandArmBody(const sim::World& world) {
  SEEKSIM_THROW_UNLESS(mj_name2id(&world.model(), mjOBJ_BODY, "hand_arm") >= 0,
                       "scene '" << world.source() << "' has no pointing hand (no body 'hand_arm'): an interaction needs a "
                                    "scene with the hand rig, such as baxter_pointing");
  return world.body_id("hand_arm");
}
}  // namespace

HandRig::HandRig(sim::World& world)
    : world_(world), m_(world.model()), arm_body_(HandArmBody(world)), mocap_(m_.body_mocapid[arm_body_]),
      tip_site_(world.site_id("hand_fingertip")), wrist_joint_(world.joint_id("hand_wrist")),
      finger_joint_(world.joint_id("hand_finger")), wrist_servo_(world.actuator_id("hand_wrist")),
      finger_servo_(world.actuator_id("hand_finger")) {
  SEEKSIM_THROW_UNLESS(mocap_ >= 0, world.source() << ": body 'hand_arm' is not a mocap body");
}

void HandRig::Apply(const HandPose& p) {
  SEEKSIM_THROW_UNLESS(p.wrist_B.allFinite() && std::isfinite(p.heading) && std::isfinite(p.tilt) && std::isfinite(p.roll),
                       "hand pose: wrist (" << p.wrist_B.transpose() << "), heading " << p.heading << ", tilt " << p.tilt
                                            << ", roll " << p.roll << " must be finite");
  mjData& d = world_.data();
  for (const auto& [joint, servo, angle, name] :
       {std::tuple{wrist_joint_, wrist_servo_, p.wrist, "wrist"}, std::tuple{finger_joint_, finger_servo_, p.finger, "finger"}}) {
    const double lo = m_.jnt_range[2 * joint], hi = m_.jnt_range[2 * joint + 1];
    SEEKSIM_THROW_UNLESS(std::isfinite(angle) && angle >= lo && angle <= hi,
                         "hand pose: " << name << " angle " << angle << " rad is outside the joint's range [" << lo << ", " << hi << "]");
    d.qpos[m_.jnt_qposadr[joint]] = angle;
    d.qvel[m_.jnt_dofadr[joint]] = 0;
    d.ctrl[servo] = angle;  // the servo holds the joint there while physics steps
  }
  // Tilt is a rotation about the forearm's y that lowers its +x: positive about +y.
  const Eigen::Quaterniond q(Eigen::AngleAxisd(p.heading, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(p.tilt, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(p.roll, Eigen::Vector3d::UnitX()));
  for (int k = 0; k < 3; ++k) d.mocap_pos[3 * mocap_ + k] = p.wrist_B[k];
  d.mocap_quat[4 * mocap_ + 0] = q.w();
  d.mocap_quat[4 * mocap_ + 1] = q.x();
  d.mocap_quat[4 * mocap_ + 2] = q.y();
  d.mocap_quat[4 * mocap_ + 3] = q.z();
  world_.Forward();
}

void HandRig::Hide() {
  world_.data().mocap_pos[3 * mocap_ + 1] = 6.0;  // out of the room
  world_.Forward();
}

HandPose HandRig::Aim(HandPose pose, const Eigen::Vector3d& p_B) {
  SEEKSIM_THROW_UNLESS(p_B.allFinite() && (p_B - pose.wrist_B).norm() > 0.2,
                       "hand aim: the point (" << p_B.transpose() << ") must be finite and over 0.2 m from the wrist ("
                                               << pose.wrist_B.transpose() << ")");
  // Turn the forearm towards the point as seen from the fingertip; the fingertip moves a little with
  // each turn, so repeat until it settles (a few iterations).
  Eigen::Vector3d from = pose.wrist_B;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d v = p_B - from;
    pose.heading = std::atan2(v.y(), v.x());
    pose.tilt = std::atan2(-v.z(), v.head<2>().norm());
    Apply(pose);
    const Eigen::Vector3d tip = Truth().fingertip_B;
    if ((tip - from).norm() < 1e-6) break;
    // The ray through the fingertip parallel to the axis should hit p: aim the axis along p - tip.
    from = tip;
  }
  return pose;
}

PointingTruth HandRig::Truth() const {
  PointingTruth t;
  t.fingertip_B = world_.site_pose(tip_site_).translation();
  t.direction_B = world_.body_pose(arm_body_).linear().col(0);
  t.wrist = world_.data().qpos[m_.jnt_qposadr[wrist_joint_]];
  t.finger = world_.data().qpos[m_.jnt_qposadr[finger_joint_]];
  return t;
}

bool HandRig::IsHandBody(int body) const {
  for (int b = body; b > 0; b = m_.body_parentid[b]) {
    if (b == arm_body_) return true;
  }
  return false;
}

std::vector<int> HandRig::PalmAndFingerGeoms() const {
  std::vector<int> geoms;
  for (int g = 0; g < m_.ngeom; ++g) {
    const int body = m_.geom_bodyid[g];
    if (body != arm_body_ && IsHandBody(body)) geoms.push_back(g);
  }
  return geoms;
}

int HandRig::VisibleHandPixels(sim::Renderer& renderer, int camera, const sim::RgbdFrame& frame) const {
  const cv::Rect all(0, 0, frame.depth.cols, frame.depth.rows);
  cv::Mat depth;
  const cv::Mat silhouette = renderer.RenderSilhouette(world_, camera, all.width, all.height, all, PalmAndFingerGeoms(), &depth);
  int visible = 0;
  for (int v = 0; v < all.height; ++v) {
    for (int u = 0; u < all.width; ++u) {
      visible += silhouette.at<unsigned char>(v, u) && std::abs(depth.at<float>(v, u) - frame.depth.at<float>(v, u)) < 0.01f;
    }
  }
  return visible;
}

}  // namespace seeksim::scenarios
