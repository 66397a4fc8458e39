#pragma once
// The shipped scenes (models/scenes/*.xml) and how a name or a path on the
// command line becomes an MJCF file, its robot camera, keyframe and sensor.

#include <string>
#include <vector>

#include "sim/world.h"

namespace seeksim::scenarios {

struct SceneInfo {
  std::string name;            // e.g. "baxter_drawer"; empty for a bare file
  std::string path;            // MJCF file
  std::string robot_camera;    // the arm's camera used by default and by benchmarks
  std::string keyframe;        // applied after loading; empty = qpos0
  std::string default_noise;   // sensor preset for this scene: "xtion" or "none"
  std::vector<std::string> arm_joints;  // the joints that move the robot camera
  std::string graph_target;    // the seed 000 target its camera looks for (a template name); empty = none
};

// The scene's world, reset to its keyframe (qpos0 when it has none).
sim::World LoadScene(const SceneInfo& scene);

// Directory of the shipped models: $SEEKSIM_MODELS_DIR, else the source tree's models/.
std::string ModelsDirectory();
// The named scenes that ship, in a fixed order.
std::vector<SceneInfo> ShippedScenes();
// A shipped scene name, or a path to an .xml file (a bare file renders with the
// perfect sensor, camera must be given). Throws naming the argument when
// it is neither a shipped scene nor an existing file.
SceneInfo ResolveScene(const std::string& name_or_path);
// The shipped scene whose graph_target is `target` (baxter_drawer for handle_drawer, ...), else the
// scene of the target's target scene file (target_scene_file.h: baxter_drawer for box, ...); throws
// naming the target and the known ones when it has neither.
SceneInfo SceneOfTarget(const std::string& target);

}  // namespace seeksim::scenarios
