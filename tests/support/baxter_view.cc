#include "tests/support/baxter_view.h"

#include <gtest/gtest.h>

#include <random>

#include "sim/arm.h"
#include "sim/renderer.h"
#include "sim/sensor_noise.h"

namespace seeksim::testing {

sim::RgbdFrame MoveToHomeViewAndRender(sim::World& world, const std::function<void(sim::World&)>& prepare,
                                       std::uint64_t noise_seed, int width, int height) {
  sim::Arm arm(world, {"left_s0", "left_s1", "left_e0", "left_e1", "left_w0", "left_w1", "left_w2"}, "left_wrist_camera");
  world.Reset("home");
  const Eigen::Isometry3d view = arm.camera_pose();
  const Eigen::VectorXd home = arm.joint_positions();
  world.Reset();
  if (prepare) prepare(world);
  world.Forward();
  world.HoldServos();
  sim::IkOptions ik;
  ik.initial_guesses = {home};
  const sim::IkResult solution = arm.SolveIk(view, ik);
  EXPECT_TRUE(solution.solved()) << solution.message;
  EXPECT_TRUE(arm.MoveTo(solution.q).settled());
  sim::Renderer renderer(world);
  sim::RenderOptions size;
  size.width = width;
  size.height = height;
  sim::RgbdFrame frame = renderer.Render(world, "left_wrist_camera", size);
  std::mt19937_64 rng(noise_seed);
  sim::ApplySensorNoise(sim::SensorNoiseOptions::Xtion(), rng, frame);
  return frame;
}

}  // namespace seeksim::testing
