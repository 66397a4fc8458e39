#include "scenarios/experiments/scene_frames.h"

#include "sim/check.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios {

SceneFrames::SceneFrames(const std::string& name_or_path, std::uint64_t seed)
    : info_(ResolveScene(name_or_path)),
      seed_(seed),
      world_(std::make_unique<sim::World>(LoadScene(info_))),
      renderer_(std::make_unique<sim::Renderer>(*world_)),
      rng_(seed) {}

std::string SceneFrames::Camera(const std::string& camera) const {
  const std::string name = camera.empty() ? info_.robot_camera : camera;
  SEEKSIM_THROW_UNLESS(!name.empty(), "--camera: '" << info_.path << "' is a bare MJCF file, name one of its cameras");
  return name;
}

sim::RgbdFrame SceneFrames::Render(const std::string& camera, int width, int height, const std::string& noise) {
  const std::string name = Camera(camera);
  const sim::SensorNoiseOptions sensor = sim::SensorNoiseOptions::FromName(Noise(noise));
  const int camera_id = world_->camera_id(name);
  sim::RenderOptions options;
  options.width = width;
  options.height = height;
  sim::RgbdFrame frame = renderer_->Render(*world_, camera_id, options);
  if (sensor.enabled()) sim::ApplySensorNoise(sensor, rng_, frame);
  return frame;
}

}  // namespace seeksim::scenarios
