#pragma once
// The scripted human's motion: timed keyframes of the forearm's pose and the
// hand's joint angles, interpolated with a minimum-jerk profile (Flash and
// Hogan's model of human reaching: at rest at every keyframe, smooth between).
//
// YAML (a scenario's hand.keyframes), angles in degrees, times in simulated seconds:
//
//   - {t: 0.0, wrist: [0.95, 0.34, 0.06], heading_deg: -150, tilt_deg: 5, wrist_deg: 14}
//   - {t: 1.0, point_at: mug}                    # turn so the pointing ray passes through the mug
//   - {t: 6.4, point_at: [1.62, -0.58, -0.18]}   # ... or through a point (base frame, m)
//
// Fields a keyframe leaves out keep the previous keyframe's values (the first's
// come from HandPose's defaults). point_at replaces heading_deg and tilt_deg.

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <vector>

#include "scenarios/setup/hand_rig.h"

namespace seeksim::scenarios {

struct HandKeyframe {
  double t = 0;
  HandPose pose;
};

class HandTrajectory {
 public:
  // At least one keyframe, times strictly increasing from t >= 0.
  explicit HandTrajectory(std::vector<HandKeyframe> keyframes);

  // Parses `keyframes`; `where` names the file and field in errors. `centre_of` gives a named
  // object's centre (throwing for unknown names); `rig` aims point_at keyframes (it poses the hand).
  static HandTrajectory FromYaml(const YAML::Node& keyframes, const std::string& where, HandRig& rig,
                                 const std::function<Eigen::Vector3d(const std::string&)>& centre_of);

  // The pose at time t: the first keyframe's before it, the last's after it.
  HandPose At(double t) const;
  double end_time() const { return keyframes_.back().t; }
  const std::vector<HandKeyframe>& keyframes() const { return keyframes_; }

 private:
  static HandTrajectory Parse(const YAML::Node& keyframes, const std::string& where, HandRig& rig,
                              const std::function<Eigen::Vector3d(const std::string&)>& centre_of);
  std::vector<HandKeyframe> keyframes_;
};

}  // namespace seeksim::scenarios
