#include "scenarios/experiments/scene_catalog.h"

#include <cstdlib>
#include <filesystem>

#include "scenarios/experiments/target_scene_file.h"
#include "sim/check.h"

namespace seeksim::scenarios {
namespace fs = std::filesystem;

std::string ModelsDirectory() {
  const char* env = std::getenv("SEEKSIM_MODELS_DIR");
  return (env && *env) ? env : SEEKSIM_MODELS_DIR;
}

std::vector<SceneInfo> ShippedScenes() {
  const std::string dir = ModelsDirectory() + "/scenes/";
  const std::vector<std::string> baxter_left = {"left_s0", "left_s1", "left_e0", "left_e1",
                                                "left_w0", "left_w1", "left_w2"};
  const std::vector<std::string> st12 = {"st12_waist", "st12_shoulder", "st12_elbow", "st12_wrist_pitch",
                                         "st12_wrist_roll"};
  return {
      {"baxter_drawer", dir + "baxter_drawer.xml", "left_wrist_camera", "home", "xtion", baxter_left, "handle_drawer"},
      {"baxter_pointing", dir + "baxter_pointing.xml", "left_wrist_camera", "home", "xtion", baxter_left, "pointing_hand"},
      {"st12_green_box", dir + "st12_green_box.xml", "st12_hand_camera", "home", "none", st12, ""},
      {"st12_empty", dir + "st12_empty.xml", "st12_hand_camera", "home", "none", st12, ""},
  };
}

SceneInfo ResolveScene(const std::string& name_or_path) {
  for (const SceneInfo& s : ShippedScenes()) {
    if (s.name == name_or_path) {
      SEEKSIM_NOT_FOUND_UNLESS(fs::is_regular_file(s.path),
                           "scene '" << s.name << "': model file '" << s.path << "' is missing");
      return s;
    }
  }
  std::string known;
  for (const SceneInfo& s : ShippedScenes()) known += (known.empty() ? "" : ", ") + s.name;
  SEEKSIM_NOT_FOUND_UNLESS(fs::is_regular_file(name_or_path),
                       "scene '" << name_or_path << "' is neither a shipped scene (" << known
                                 << ") nor an existing MJCF file");
  return SceneInfo{"", name_or_path, "", "", "none", {}, ""};
}

SceneInfo SceneOfTarget(const std::string& target) {
  for (const SceneInfo& s : ShippedScenes()) {
    if (!s.graph_target.empty() && s.graph_target == target) return ResolveScene(s.name);
  }
  return ResolveScene(LoadShippedTargetSceneFile(target).scene);  // throws, naming the targets with a scene
}

sim::World LoadScene(const SceneInfo& scene) {
  sim::World world = sim::World::FromFile(scene.path);
  world.Reset(scene.keyframe);
  return world;
}

}  // namespace seeksim::scenarios
