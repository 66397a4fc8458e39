#include "scenarios/render_command.h"

#include <random>

#include "scenarios/build_info.h"
#include "scenarios/scene_catalog.h"
#include "sim/check.h"
#include "sim/renderer.h"
#include "sim/sensor_noise.h"
#include "sim/world.h"

namespace seeksim::scenarios {

RenderReport RenderToDirectory(const RenderRequest& request) {
  const SceneInfo scene = ResolveScene(request.scene);
  SEEKSIM_THROW_UNLESS(!request.out.empty(), "--out: an output directory is required");
  const std::string camera = request.camera.empty() ? scene.robot_camera : request.camera;
  SEEKSIM_THROW_UNLESS(!camera.empty(),
                       "--camera: '" << scene.path << "' is a bare MJCF file, name one of its cameras");
  const std::string noise = request.noise.empty() ? scene.default_noise : request.noise;
  const sim::SensorNoiseOptions sensor = sim::SensorNoiseOptions::FromName(noise);

  sim::World world = sim::World::FromFile(scene.path);
  if (!scene.keyframe.empty()) world.Reset(scene.keyframe);
  const int camera_id = world.camera_id(camera);
  sim::Renderer renderer(world);
  sim::RenderOptions options;
  options.width = request.width;
  options.height = request.height;
  sim::RgbdFrame frame = renderer.Render(world, camera_id, options);
  std::mt19937_64 rng(request.seed);
  if (sensor.enabled()) sim::ApplySensorNoise(sensor, rng, frame);

  nlohmann::json metadata = {{"scene", scene.name.empty() ? scene.path : scene.name},
                             {"scene_file", scene.path},
                             {"seed", request.seed},
                             {"noise", noise},
                             {"git_revision", kGitRevision}};
  RenderReport report;
  report.scene_path = scene.path;
  report.camera = camera;
  report.noise = noise;
  report.gl = renderer.gl_renderer();
  report.files = sim::WriteFrame(frame, request.out, metadata);
  report.valid_depth_pixels = cv::countNonZero(frame.depth == frame.depth);
  return report;
}

}  // namespace seeksim::scenarios
