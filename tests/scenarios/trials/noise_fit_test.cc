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

// Two frames of walls at 1, 2 and 3 m, each filling a third of the view, with the given noise.
std::vector<sim::SensorFrame> RenderedWalls(const sim::SensorNoiseOptions& noise) {
  sim::World world = sim::World::FromString(SceneXml(R"(
    <geom name="near" type="box" pos="1 0.45 1" size="0.01 0.3 2" rgba="0.8 0.8 0.8 1"/>
    <geom name="middle" type="box" pos="2 0 1" size="0.01 0.4 2" rgba="0.8 0.8 0.8 1"/>
    <geom name="far" type="box" pos="3 -0.9 1" size="0.01 0.7 2" rgba="0.8 0.8 0.8 1"/>
    <camera name="eye" pos="0 0 1" xyaxes="0 -1 0 0 0 1" fovy="50"/>)"));
  sim::Renderer renderer(world);
  std::vector<sim::SensorFrame> frames;
  std::mt19937_64 rng(7);
  for (int i = 0; i < 2; ++i) {
    sim::RgbdFrame frame = renderer.Render(world, "eye");
    sim::ApplySensorNoise(noise, rng, frame);
    frames.push_back(frame);
  }
  return frames;
}

NoiseFit FitWalls(const sim::SensorNoiseOptions& noise) {
  NoiseFitOptions o;
  o.segmentation.max_curvature = 0.03;
  return FitSensorNoise(RenderedWalls(noise), o);
}

// Independent noise of a known sigma(z), no quantization: the fit finds sigma(z) and no smoothing.
TEST_F(NoiseFitTest, RecoversTheSigmaOfARenderedSensor) {
  sim::SensorNoiseOptions noise;
  noise.depth_sigma_const = 0.0005;
  noise.depth_sigma_quadratic = 0.0012;  // Kinect-like: 1.7 mm at 1 m, 11 mm at 3 m
  const NoiseFit fit = FitWalls(noise);
  ASSERT_GE(fit.bins.size(), 3u);
  for (const NoiseBin& b : fit.bins) {
    EXPECT_NEAR(b.sigma, noise.DepthSigma(b.z), 0.1 * noise.DepthSigma(b.z)) << "at z " << b.z;
  }
  EXPECT_LT(fit.max_relative_error, 0.1);
  EXPECT_NEAR(fit.sigma_quadratic, 0.0012, 0.0001);
  EXPECT_LT(fit.lateral_length_px, 0.3);
  EXPECT_LT(fit.residual_error, 0.1);
  // The preset it writes loads back as the same model.
  const sim::SensorNoiseOptions back = [&] {
    const std::string path = ::testing::TempDir() + "/fitted_noise.yaml";
    std::ofstream(path) << fit.fitted.ToYaml("a test");
    return sim::SensorNoiseOptions::Load(path);
  }();
  EXPECT_DOUBLE_EQ(back.depth_sigma_quadratic, fit.fitted.depth_sigma_quadratic);
  EXPECT_DOUBLE_EQ(back.edge_dropout, fit.fitted.edge_dropout);
  EXPECT_DOUBLE_EQ(back.lateral_length_px, fit.fitted.lateral_length_px);
}

// The Xtion-like quantization and a lateral smoothing of 2 px, as the real Kinects measured have
// (1.4-1.9 px): the fit finds the smoothing's length and the per-pixel sigma under both.
TEST_F(NoiseFitTest, RecoversTheLateralSmoothingOfAQuantizedSensor) {
  sim::SensorNoiseOptions noise;
  noise.depth_sigma_quadratic = 0.0015;
  noise.baseline = 0.075;
  noise.subpixel = 8;
  noise.lateral_length_px = 2.0;
  const NoiseFit fit = FitWalls(noise);
  ASSERT_GE(fit.bins.size(), 3u);
  EXPECT_NEAR(fit.lateral_length_px, 2.0, 0.3);
  // The walls' bins within 15%; the floor's small bins (a few hundred to a few thousand points,
  // seen at a grazing slope) within 25%. The fit simulates the model on one 64x64 patch with a
  // fixed seed, so its estimate moves with the generator's realization: the three walls gave
  // +2.5, +1.6 and -6.2% with std::normal_distribution, -6.1, -11.0 and -2.1% with per-row cv::RNG.
  for (const NoiseBin& b : fit.bins) {
    const double tolerance = b.points >= 20000 ? 0.15 : 0.25;
    EXPECT_NEAR(b.sigma, noise.DepthSigma(b.z), tolerance * noise.DepthSigma(b.z)) << "at z " << b.z << ", " << b.points << " points";
  }
  EXPECT_NEAR(fit.sigma_quadratic, 0.0015, 0.0002);
  // The worst bin and lag (a small floor bin) within 25%: the estimator's own scatter there.
  EXPECT_LT(fit.residual_error, 0.25);
  EXPECT_NEAR(fit.fitted.subpixel, 8, 1);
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
