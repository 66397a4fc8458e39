#include "scenarios/setup/hand_rig.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "scenarios/setup/target_dataset.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::scenarios {
namespace {

class HandRigTest : public testing::MujocoTest {};

// The visible palm and finger from one silhouette pass (what the interaction counts without the label
// pass) agree with the segmentation pass's body labels, and a hidden hand shows none.
TEST_F(HandRigTest, VisibleHandPixelsAgreeWithTheBodyLabels) {
  TargetScene scene("pointing_hand");
  sim::World& world = scene.world();
  const int camera = world.camera_id("left_wrist_camera");
  const int palm = world.body_id("hand"), finger = world.body_id("hand_index");
  std::mt19937_64 rng(4);
  int checked = 0;
  for (int i = 0; i < 6 && checked < 3; ++i) {
    const Eigen::Vector3d look = scene.Place(true, rng);
    const std::optional<sim::RgbdFrame> frame = scene.View(look, rng, 640, 480);
    if (!frame) continue;
    const HandRig rig(world);
    int labelled = 0;
    for (int v = 0; v < frame->body_labels.rows; ++v) {
      for (int u = 0; u < frame->body_labels.cols; ++u) {
        const int b = frame->body_labels.at<int>(v, u);
        labelled += b == palm || b == finger;
      }
    }
    const int visible = rig.VisibleHandPixels(scene.renderer(), camera, *frame);
    EXPECT_GT(labelled, 1500) << "frame " << i;
    EXPECT_NEAR(visible, labelled, 0.05 * labelled) << "frame " << i;
    ++checked;
  }
  EXPECT_EQ(checked, 3);
  const Eigen::Vector3d look = scene.Place(false, rng);
  std::optional<sim::RgbdFrame> frame;
  while (!frame) frame = scene.View(look, rng, 640, 480);
  EXPECT_EQ(HandRig(world).VisibleHandPixels(scene.renderer(), camera, *frame), 0);
}

}  // namespace
}  // namespace seeksim::scenarios
