#include "scenarios/trials/noise_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "sim/check.h"
#include "sim/renderer.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::scenarios {
namespace {

using testing::SceneXml;

class NoiseFitTest : public testing::MujocoTest {};

// Walls at 1, 2 and 3 m, each filling a third of the view, with the Xtion-like noise of a known
// sigma(z) (no quantization, which the second differences would see as noise too): the fit finds it.
TEST_F(NoiseFitTest, RecoversTheSigmaOfARenderedSensor) {
  sim::World world = sim::World::FromString(SceneXml(R"(
    <geom name="near" type="box" pos="1 0.45 1" size="0.01 0.3 2" rgba="0.8 0.8 0.8 1"/>
    <geom name="middle" type="box" pos="2 0 1" size="0.01 0.4 2" rgba="0.8 0.8 0.8 1"/>
    <geom name="far" type="box" pos="3 -0.9 1" size="0.01 0.7 2" rgba="0.8 0.8 0.8 1"/>
    <camera name="eye" pos="0 0 1" xyaxes="0 -1 0 0 0 1" fovy="50"/>)"));
  sim::Renderer renderer(world);
  sim::SensorNoiseOptions noise;
  noise.depth_sigma_const = 0.0005;
  noise.depth_sigma_quadratic = 0.0012;  // Kinect-like: 1.7 mm at 1 m, 11 mm at 3 m
  std::vector<sim::SensorFrame> frames;
  std::mt19937_64 rng(7);
  for (int i = 0; i < 2; ++i) {
    sim::RgbdFrame frame = renderer.Render(world, "eye");
    sim::ApplySensorNoise(noise, rng, frame);
    frames.push_back(frame);
  }
  NoiseFitOptions o;
  o.segmentation.max_curvature = 0.03;
  const NoiseFit fit = FitSensorNoise(frames, o);
  ASSERT_GE(fit.bins.size(), 3u);
  for (const NoiseBin& b : fit.bins) {
    EXPECT_NEAR(b.sigma, noise.DepthSigma(b.z), 0.1 * noise.DepthSigma(b.z)) << "at z " << b.z;
  }
  EXPECT_LT(fit.max_relative_error, 0.1);
  EXPECT_NEAR(fit.sigma_quadratic, 0.0012, 0.0001);
  // The preset it writes loads back as the same model.
  const sim::SensorNoiseOptions back = [&] {
    const std::string path = ::testing::TempDir() + "/fitted_noise.yaml";
    std::ofstream(path) << fit.fitted.ToYaml("a test");
    return sim::SensorNoiseOptions::Load(path);
  }();
  EXPECT_DOUBLE_EQ(back.depth_sigma_quadratic, fit.fitted.depth_sigma_quadratic);
  EXPECT_DOUBLE_EQ(back.edge_dropout, fit.fitted.edge_dropout);
}

TEST_F(NoiseFitTest, AFrameWithoutLargePlanesIsRefused) {
  sim::World world = sim::World::FromString(SceneXml(R"(
    <geom name="ball" type="sphere" pos="1 0 0" size="0.1" rgba="0.8 0.8 0.8 1"/>
    <camera name="eye" pos="0 0 0" xyaxes="0 -1 0 0 0 1" fovy="50"/>)"));  // the floor edge-on
  sim::Renderer renderer(world);
  EXPECT_THROW(FitSensorNoise({renderer.Render(world, "eye")}), Error);
}

}  // namespace
}  // namespace seeksim::scenarios
