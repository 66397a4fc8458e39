// `seeksim scenes`: the shipped scenes, their cameras and sensors (experiments/scene_catalog.h).

#include <iostream>

#include "scenarios/cli/verb.h"
#include "scenarios/experiments/scene_catalog.h"
#include "sim/world.h"

namespace seeksim::scenarios::cli {

Verb AddScenesVerb(CLI::App& parent) {
  CLI::App* c = parent.add_subcommand("scenes", "list the shipped scenes and their cameras");
  return {c, [] {
            for (const SceneInfo& s : ShippedScenes()) {
              const sim::World world = sim::World::FromFile(s.path);
              std::cout << s.name << "  (" << s.path << ")\n  cameras:";
              for (const std::string& camera : world.camera_names()) std::cout << " " << camera;
              std::cout << "\n  robot camera: " << s.robot_camera << ", sensor: " << s.default_noise << "\n";
            }
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli
