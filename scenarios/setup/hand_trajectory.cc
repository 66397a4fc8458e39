#include "scenarios/setup/hand_trajectory.h"

#include <cmath>

#include "sim/check.h"
#include "sim/yaml_fields.h"

namespace seeksim::scenarios {
namespace {

constexpr double kDeg = M_PI / 180;

// Minimum jerk: position s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5, zero velocity and acceleration at both ends.
double MinimumJerk(double tau) { return tau * tau * tau * (10 + tau * (-15 + 6 * tau)); }

double Lerp(double a, double b, double s) { return a + (b - a) * s; }

// The heading closest to `previous` that is equal to `heading` modulo a turn, so interpolation takes the short way.
double Unwrapped(double heading, double previous) { return previous + std::remainder(heading - previous, 2 * M_PI); }

}  // namespace

HandTrajectory::HandTrajectory(std::vector<HandKeyframe> keyframes) : keyframes_(std::move(keyframes)) {
  SEEKSIM_THROW_UNLESS(!keyframes_.empty(), "hand trajectory: no keyframes");
  SEEKSIM_THROW_UNLESS(keyframes_[0].t >= 0, "hand trajectory: the first keyframe's t = " << keyframes_[0].t << " is negative");
  for (size_t i = 1; i < keyframes_.size(); ++i) {
    SEEKSIM_THROW_UNLESS(keyframes_[i].t > keyframes_[i - 1].t, "hand trajectory: keyframe " << i << " t = " << keyframes_[i].t
                                                                 << " is not after keyframe " << i - 1 << "'s " << keyframes_[i - 1].t);
    keyframes_[i].pose.heading = Unwrapped(keyframes_[i].pose.heading, keyframes_[i - 1].pose.heading);
  }
}

HandTrajectory HandTrajectory::FromYaml(const YAML::Node& list, const std::string& where, HandRig& rig,
                                        const std::function<Eigen::Vector3d(const std::string&)>& centre_of) {
  try {
    return Parse(list, where, rig, centre_of);
  } catch (const YAML::Exception& e) {
    SEEKSIM_THROW(where << ": malformed keyframes (line " << e.mark.line + 1 << "): " << e.msg);
  }
}

HandTrajectory HandTrajectory::Parse(const YAML::Node& list, const std::string& where, HandRig& rig,
                                     const std::function<Eigen::Vector3d(const std::string&)>& centre_of) {
  SEEKSIM_THROW_UNLESS(list.IsSequence() && list.size() > 0, where << ": must be a non-empty list of keyframes");
  std::vector<HandKeyframe> out;
  HandPose pose;
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node k = list[i];
    const std::string at = where + "[" + std::to_string(i) + "]";
    yaml::CheckKeys(k, {"t", "wrist", "heading_deg", "tilt_deg", "roll_deg", "wrist_deg", "finger_deg", "point_at"}, at);
    HandKeyframe f;
    f.t = yaml::NumberIn(k, "t", 0, 3600, at);
    if (k["wrist"]) pose.wrist_B = yaml::Vector3(k, "wrist", at);
    pose.heading = yaml::NumberOr(k, "heading_deg", pose.heading / kDeg, -360, 360, at) * kDeg;
    pose.tilt = yaml::NumberOr(k, "tilt_deg", pose.tilt / kDeg, -80, 80, at) * kDeg;
    pose.roll = yaml::NumberOr(k, "roll_deg", pose.roll / kDeg, -90, 90, at) * kDeg;
    pose.wrist = yaml::NumberOr(k, "wrist_deg", pose.wrist / kDeg, -34, 51, at) * kDeg;
    pose.finger = yaml::NumberOr(k, "finger_deg", pose.finger / kDeg, -11, 68, at) * kDeg;
    if (const YAML::Node p = k["point_at"]) {
      SEEKSIM_THROW_UNLESS(!k["heading_deg"] && !k["tilt_deg"], at << ": point_at and heading_deg/tilt_deg exclude each other");
      Eigen::Vector3d target;
      if (p.IsScalar()) {
        try {
          target = centre_of(p.Scalar());
        } catch (const Error& e) {
          SEEKSIM_THROW(at << ": field 'point_at' = '" << p.Scalar() << "': " << e.what());
        }
      } else {
        target = yaml::Vector3(k, "point_at", at);
      }
      try {
        pose = rig.Aim(pose, target);
      } catch (const Error& e) {
        SEEKSIM_THROW(at << ": " << e.what());
      }
    }
    f.pose = pose;
    out.push_back(f);
  }
  try {
    return HandTrajectory(std::move(out));
  } catch (const Error& e) {
    SEEKSIM_THROW(where << ": " << e.what());
  }
}

HandPose HandTrajectory::At(double t) const {
  if (t <= keyframes_.front().t) return keyframes_.front().pose;
  if (t >= keyframes_.back().t) return keyframes_.back().pose;
  size_t i = 1;
  while (keyframes_[i].t < t) ++i;
  const HandKeyframe &a = keyframes_[i - 1], &b = keyframes_[i];
  const double s = MinimumJerk((t - a.t) / (b.t - a.t));
  HandPose p;
  p.wrist_B = a.pose.wrist_B + s * (b.pose.wrist_B - a.pose.wrist_B);
  p.heading = Lerp(a.pose.heading, b.pose.heading, s);
  p.tilt = Lerp(a.pose.tilt, b.pose.tilt, s);
  p.roll = Lerp(a.pose.roll, b.pose.roll, s);
  p.wrist = Lerp(a.pose.wrist, b.pose.wrist, s);
  p.finger = Lerp(a.pose.finger, b.pose.finger, s);
  return p;
}

}  // namespace seeksim::scenarios
