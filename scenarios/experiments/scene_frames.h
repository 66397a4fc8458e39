#pragma once
// A scene to draw frames from: a shipped scene (or an MJCF file) loaded at its
// keyframe, its renderer, and the sensor model's generator seeded once. What
// `seeksim render` and the Python module's Scene render with: the first frame
// after construction from seed s is the one `seeksim render --seed s` writes,
// and each later frame draws on from the same generator.

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "scenarios/experiments/scene_catalog.h"
#include "sim/renderer.h"
#include "sim/rgbd_frame.h"
#include "sim/world.h"

namespace seeksim::scenarios {

class SceneFrames {
 public:
  // ResolveScene(name_or_path), loaded; throws seeksim::Error naming the scene when it is neither a
  // shipped scene nor a readable MJCF file, or when no GL back-end is available.
  SceneFrames(const std::string& name_or_path, std::uint64_t seed);

  const SceneInfo& info() const { return info_; }
  std::uint64_t seed() const { return seed_; }
  // The model's cameras, in model order.
  std::vector<std::string> cameras() const { return world_->camera_names(); }
  // The camera `camera` names: empty means the scene's robot camera (a bare file has none: throws).
  std::string Camera(const std::string& camera) const;
  // The sensor preset `noise` names: empty means the scene's default (a bare file's: none).
  std::string Noise(const std::string& noise) const { return noise.empty() ? info_.default_noise : noise; }

  // Camera `camera` (Camera()) at width x height in the world's current state, with the sensor model
  // `noise` (Noise(): a preset of sim::NoisePresets or a preset .yaml file) drawn from the generator.
  // Throws naming the camera, size or preset that is not valid.
  sim::RgbdFrame Render(const std::string& camera, int width, int height, const std::string& noise);

  sim::World& world() { return *world_; }
  const sim::World& world() const { return *world_; }
  // The GL renderer's name (e.g. "llvmpipe (LLVM 15.0.6, 256 bits), GL 4.5").
  std::string gl() const { return renderer_->gl_renderer(); }

 private:
  SceneInfo info_;
  std::uint64_t seed_;
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<sim::Renderer> renderer_;
  std::mt19937_64 rng_;
};

}  // namespace seeksim::scenarios
