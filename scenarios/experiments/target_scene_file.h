#pragma once
// Where the frames of a target that needs no code of its own come from: a
// target scene file (models/targets/<target>.yaml) names a shipped scene, the
// bodies that are the target's instances, the bodies taken out of every frame,
// and where an instance is placed and the wrist camera looks from. One
// instance is placed per frame with the target; frames without it move every
// instance out of the workspace. Units: metres and degrees, base frame (z up).
//
//   target: box                     # the template it is drawn for
//   scene: baxter_drawer            # a shipped scene
//   instances: [drawer_room_clutter_0, drawer_room_clutter_2]
//   remove: [drawer_cabinet]        # out of the workspace in every frame (optional)
//   place: {x: [0.8, 1.1], y: [-0.3, 0.3], yaw_deg: [-180, 180]}   # the instance's origin; z stays
//   look: [0, 0, 0.1]               # the camera looks at the instance's origin plus this
//   eye_jitter: [0.1, 0.1, 0.08]    # the arm's home eye moved by up to this (optional)

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace seeksim::scenarios {

struct TargetSceneFile {
  std::string file;        // where it was read from (for errors)
  std::string target;
  std::string scene;
  std::vector<std::string> instances, remove;
  std::pair<double, double> x, y, yaw_deg;
  Eigen::Vector3d look = Eigen::Vector3d::Zero();
  Eigen::Vector3d eye_jitter = Eigen::Vector3d(0.1, 0.1, 0.08);
};

// Reads and checks a target scene file; errors name the file, the field and the value.
TargetSceneFile LoadTargetSceneFile(const std::string& path);
// models/targets/<target>.yaml, for the targets shipped with one.
std::string TargetSceneFilePath(const std::string& target);
// The shipped target scene file of `target`; throws, listing the targets with a scene, when it has none.
TargetSceneFile LoadShippedTargetSceneFile(const std::string& target);
// The placer a shipped target's template names (setup/target_placer.h: placed by code of its own, the
// drawer cabinet scaled, the pointing forearm articulated); empty where its scene file places it.
std::string TemplatePlacer(const std::string& target);
// The targets a TargetScene can place (the CLI's choices for table3 and bench detect, and a detection
// scenario's): those with a placer of their own, then every target with a shipped target scene file.
std::vector<std::string> TargetSceneNames();

}  // namespace seeksim::scenarios
