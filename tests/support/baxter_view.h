#pragma once
// Closed-loop set-up shared by the seed 000 suites: the Baxter moves its left
// wrist camera to the pose of a scene's "home" view (IK from the zero pose,
// then physics), and renders it with the Xtion model.

#include <cstdint>
#include <functional>

#include "sim/rgbd_frame.h"
#include "sim/world.h"

namespace seeksim::testing {

// `world` is reset to qpos0, `prepare` changes it (moves objects away, sets
// joints), then the arm moves and the frame is rendered with noise seeded
// by `noise_seed`. Test failures (IK, settling) are reported through gtest.
sim::RgbdFrame MoveToHomeViewAndRender(sim::World& world, const std::function<void(sim::World&)>& prepare,
                                       std::uint64_t noise_seed, int width = 640, int height = 480);

}  // namespace seeksim::testing
