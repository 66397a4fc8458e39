#pragma once
// The scripted human of baxter_pointing (models/objects/hand_arm.xml): a mocap
// forearm with a wrist hinge and an index-finger hinge, posed kinematically.
// Used by the pointing-hand dataset and the scripted interaction sessions;
// its ground truth goes to scoring only.

#include <Eigen/Geometry>
#include <vector>

#include "sim/renderer.h"
#include "sim/rgbd_frame.h"
#include "sim/world.h"

namespace seeksim::scenarios {

// The forearm's pose in the base frame and the hand's joint angles (rad).
struct HandPose {
  Eigen::Vector3d wrist_B = Eigen::Vector3d(0.85, 0.42, 0.0);
  double heading = -M_PI / 2;  // of the forearm axis about +z, 0 = +x
  double tilt = 0.2;           // of the forearm axis below the horizontal
  double roll = 0;             // about the forearm axis
  double wrist = 0.25;         // hand_wrist: positive bends the hand down
  double finger = 0;           // hand_finger: 0 = straight (pointing)
};

struct PointingTruth {
  Eigen::Vector3d fingertip_B = Eigen::Vector3d::Zero();  // site hand_fingertip
  Eigen::Vector3d direction_B = Eigen::Vector3d::Zero();  // the forearm's axis (hand_arm +x), unit
  double wrist = 0, finger = 0;                           // joint angles, rad
};

class HandRig {
 public:
  // Throws when the world has no mocap body hand_arm with the joints hand_wrist and hand_finger.
  explicit HandRig(sim::World& world);

  // Sets the forearm and the hand's joints (at rest, their servos' targets on them) and runs
  // mj_forward; the robot's servos are left alone.
  // Throws on non-finite values or joint angles outside the joints' ranges.
  void Apply(const HandPose& pose);
  // Takes the forearm out of the room.
  void Hide();
  // `pose` turned (heading and tilt) so that the pointing ray, from the fingertip along the forearm
  // axis, passes through p_B. Applies the result. Throws when p_B is at the wrist.
  HandPose Aim(HandPose pose, const Eigen::Vector3d& p_B);
  PointingTruth Truth() const;
  // Whether `body` is the forearm or one of its children.
  bool IsHandBody(int body) const;
  // The hand's own geoms: the palm and the index finger (the bodies below the forearm), not the sleeve.
  std::vector<int> PalmAndFingerGeoms() const;
  // Scoring only: the pixels of `frame` (before the sensor model) that show the palm or the finger: its
  // silhouette from `camera`, where nothing stands in front of it (within 1 cm of the frame's depth).
  int VisibleHandPixels(sim::Renderer& renderer, int camera, const sim::RgbdFrame& frame) const;

 private:
  sim::World& world_;
  const mjModel& m_;
  int arm_body_, mocap_, tip_site_;
  int wrist_joint_, finger_joint_, wrist_servo_, finger_servo_;
};

}  // namespace seeksim::scenarios
