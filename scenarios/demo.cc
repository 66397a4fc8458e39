#include "scenarios/demo.h"

#include <filesystem>

#include "scenarios/render_command.h"
#include "scenarios/scene_catalog.h"
#include "sim/world.h"

namespace seeksim::scenarios {

int RunDemo(const std::string& out, std::uint64_t seed, std::ostream& log) {
  int written = 0;
  for (const SceneInfo& scene : ShippedScenes()) {
    const sim::World world = sim::World::FromFile(scene.path);
    for (const std::string& camera : world.camera_names()) {
      RenderRequest request;
      request.scene = scene.name;
      request.camera = camera;
      request.seed = seed;
      request.previews = true;
      request.out = (std::filesystem::path(out) / scene.name / camera).string();
      const RenderReport report = RenderToDirectory(request);
      log << scene.name << " / " << camera << " (" << report.noise << "): " << request.out
          << "/rgb.png\n";
      ++written;
    }
  }
  return written;
}

}  // namespace seeksim::scenarios
