#include "sim/sensor_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <tbb/global_control.h>

#include "sim/check.h"
#include "sim/renderer.h"
#include "tests/support/error_of.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::sim {
namespace {

using testing::SceneXml;

class SensorNoiseTest : public testing::MujocoTest {};

// A frame of the floor seen straight down from `height`: constant true depth.
RgbdFrame FloorFrame(double height) {
  World world = World::FromString(SceneXml("<camera name='down' pos='0 0 " + std::to_string(height) +
                                           "' fovy='45'/>"));
  Renderer renderer(world);
  return renderer.Render(world, "down");
}

// Standard deviation of the finite depths.
double DepthStd(const cv::Mat& depth, int* count) {
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int v = 0; v < depth.rows; ++v) {
    for (int u = 0; u < depth.cols; ++u) {
      const double z = depth.at<float>(v, u);
      if (!std::isfinite(z)) continue;
      sum += z;
      sum2 += z * z;
      ++n;
    }
  }
  *count = n;
  const double mean = sum / n;
  return std::sqrt(sum2 / n - mean * mean);
}

TEST_F(SensorNoiseTest, DepthSigmaMatchesItsFormulaAtOneAndTwoMetres) {
  SensorNoiseOptions o;
  o.depth_sigma_const = 0.0005;
  o.depth_sigma_quadratic = 0.0015;
  for (double z : {1.0, 2.0}) {
    RgbdFrame frame = FloorFrame(z);
    std::mt19937_64 rng(7);
    ApplySensorNoise(o, rng, frame);
    int n = 0;
    const double sigma = DepthStd(frame.depth, &n);
    EXPECT_GT(n, 300000);
    EXPECT_NEAR(sigma, o.DepthSigma(z), 0.10 * o.DepthSigma(z)) << "at " << z << " m";
  }
}

TEST_F(SensorNoiseTest, XtionDepthStaysOnTheDisparityLattice) {
  RgbdFrame frame = FloorFrame(1.5);
  const SensorNoiseOptions o = SensorNoiseOptions::Xtion();
  std::mt19937_64 rng(3);
  ApplySensorNoise(o, rng, frame);
  const double fb = frame.intrinsics.fx * o.baseline;
  int checked = 0;
  for (int v = 0; v < frame.height(); v += 7) {
    for (int u = 0; u < frame.width(); u += 7) {
      const double z = frame.depth.at<float>(v, u);
      if (!std::isfinite(z)) continue;
      const double steps = fb / z * o.subpixel;  // disparity in 1/8 px
      EXPECT_NEAR(steps, std::round(steps), 1e-3 * steps);
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST_F(SensorNoiseTest, RangeLimitsDropEverythingOutside) {
  SensorNoiseOptions o;
  o.min_range = 0.8;
  RgbdFrame near = FloorFrame(0.5);
  std::mt19937_64 rng(1);
  ApplySensorNoise(o, rng, near);
  EXPECT_EQ(cv::countNonZero(near.depth == near.depth), 0);  // NaN != NaN
}

TEST_F(SensorNoiseTest, EdgesOfABoxLoseReturnsFlatRegionsKeepThem) {
  World world = World::FromString(SceneXml(R"(<camera name="down" pos="0 0 1.5" fovy="45"/>
      <geom type="box" pos="0 0 0.2" size="0.15 0.15 0.2"/>)"));
  Renderer renderer(world);
  RgbdFrame frame = renderer.Render(world, "down");
  SensorNoiseOptions o;
  o.edge_jump = 0.03;
  o.edge_dropout = 1.0;
  std::mt19937_64 rng(1);
  const cv::Mat before = frame.depth.clone();
  ApplySensorNoise(o, rng, frame);
  int dropped = 0;
  for (int v = 0; v < frame.height(); ++v) {
    for (int u = 0; u < frame.width(); ++u) {
      if (std::isfinite(before.at<float>(v, u)) && !std::isfinite(frame.depth.at<float>(v, u))) ++dropped;
    }
  }
  // The box outline is roughly 4 x 140 px long, one pixel each side.
  EXPECT_GT(dropped, 400);
  EXPECT_LT(dropped, 3000);
  EXPECT_TRUE(std::isfinite(frame.depth.at<float>(240, 320)));
  EXPECT_TRUE(std::isfinite(frame.depth.at<float>(10, 10)));
}

// The lateral smoothing keeps each pixel's sigma at sigma(z) and correlates neighbours by the
// kernel's correlation (lag 1 and 4 along a row).
TEST_F(SensorNoiseTest, LateralSmoothingKeepsSigmaAndCorrelatesNeighbours) {
  SensorNoiseOptions o;
  o.depth_sigma_const = 0.002;
  o.lateral_length_px = 2.0;
  RgbdFrame frame = FloorFrame(1.0);
  const cv::Mat clean = frame.depth.clone();
  std::mt19937_64 rng(3);
  ApplySensorNoise(o, rng, frame);
  const cv::Mat e = frame.depth - clean;
  double sq = 0, lag1 = 0, lag4 = 0;
  int n = 0;
  for (int v = 20; v < e.rows - 20; ++v) {
    for (int u = 20; u < e.cols - 20; ++u) {
      const double x = e.at<float>(v, u);
      sq += x * x, lag1 += x * e.at<float>(v, u + 1), lag4 += x * e.at<float>(v, u + 4), ++n;
    }
  }
  EXPECT_NEAR(std::sqrt(sq / n), 0.002, 0.0002);
  const std::vector<double> kernel = LateralKernel(2.0);
  EXPECT_NEAR(lag1 / sq, LateralCorrelation(kernel, 1), 0.05);
  EXPECT_NEAR(lag4 / sq, LateralCorrelation(kernel, 4), 0.05);
  EXPECT_GT(LateralCorrelation(kernel, 1), 0.8);
  EXPECT_DOUBLE_EQ(LateralCorrelation(LateralKernel(0), 1), 0.0);
}

// A bar 1.5 cm wide standing 2 cm off a floor 1.4 m below: the smoothing flattens its relief (as a
// real sensor's does to a handle) but does not reach across the bar's edges into the floor beyond
// them, nor across a depth jump.
TEST_F(SensorNoiseTest, LateralSmoothingFlattensSmallRelief) {
  World world = World::FromString(SceneXml(R"(<camera name="down" pos="0 0 1.4" fovy="45"/>
      <geom type="box" pos="0 0 0.01" size="0.0075 0.1 0.01"/>
      <geom type="box" pos="0.25 0 0.2" size="0.05 0.05 0.2"/>)"));
  Renderer renderer(world);
  const RgbdFrame clean = renderer.Render(world, "down");
  auto relief = [&](double length, double* tower_edge) {
    RgbdFrame f = clean;
    f.depth = clean.depth.clone();
    SensorNoiseOptions o;
    o.lateral_length_px = length;
    o.edge_jump = 0.03;
    std::mt19937_64 rng(1);
    ApplySensorNoise(o, rng, f);
    // The bar's centre row: floor depth minus the bar's depth at its middle.
    const int v = f.height() / 2, u = f.width() / 2;
    if (tower_edge) {
      // The tower's top, 1 m from the camera: the pixel just inside its far edge (x = 0.3 m, with the
      // floor 0.4 m below beyond it) keeps its depth. (Its near edge meets its side face, which the
      // camera sees and the smoothing rounds, as a real sensor rounds a convex corner.)
      const Eigen::Vector2d p = *f.intrinsics.Project(Eigen::Vector3d(0.2985, 0.0, 1.0));
      *tower_edge = f.depth.at<float>(static_cast<int>(p.y()), static_cast<int>(p.x()));
    }
    return f.depth.at<float>(v, u + 40) - f.depth.at<float>(v, u);
  };
  double edge_sharp = 0, edge_smooth = 0;
  const double sharp = relief(0, &edge_sharp), smooth = relief(2.5, &edge_smooth);
  EXPECT_NEAR(sharp, 0.02, 0.001);
  EXPECT_LT(smooth, 0.8 * sharp);  // of a 6 px bar, L = 2.5 px keeps about 3/4
  EXPECT_GT(smooth, 0.002);
  EXPECT_NEAR(edge_smooth, edge_sharp, 1e-4);
}

TEST_F(SensorNoiseTest, SameSeedSameFrameOtherSeedOtherFrame) {
  const RgbdFrame clean = FloorFrame(1.2);
  auto noisy = [&](std::uint64_t seed) {
    RgbdFrame f = clean;
    f.depth = clean.depth.clone();
    f.rgb = clean.rgb.clone();
    std::mt19937_64 rng(seed);
    ApplySensorNoise(SensorNoiseOptions::Xtion(), rng, f);
    return f;
  };
  const RgbdFrame a = noisy(5), b = noisy(5), c = noisy(6);
  EXPECT_EQ(0, std::memcmp(a.depth.data, b.depth.data, a.depth.total() * 4));
  EXPECT_EQ(cv::norm(a.rgb, b.rgb, cv::NORM_INF), 0);
  EXPECT_NE(0, std::memcmp(a.depth.data, c.depth.data, a.depth.total() * 4));
}

// Rows run in parallel, each from its own stream: one thread or many give the same bytes, with the
// smoothing (which reads whole rows and columns) on.
TEST_F(SensorNoiseTest, TheFrameDoesNotDependOnTheThreadCount) {
  const RgbdFrame clean = FloorFrame(1.2);
  SensorNoiseOptions o = SensorNoiseOptions::Xtion();
  o.lateral_length_px = 1.5;
  auto noisy = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    RgbdFrame f = clean;
    f.depth = clean.depth.clone();
    f.rgb = clean.rgb.clone();
    std::mt19937_64 rng(9);
    ApplySensorNoise(o, rng, f);
    return f;
  };
  const RgbdFrame one = noisy(1), many = noisy(4);
  EXPECT_EQ(0, std::memcmp(one.depth.data, many.depth.data, one.depth.total() * 4));
  EXPECT_EQ(cv::norm(one.rgb, many.rgb, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(one.rgb, clean.rgb, cv::NORM_INF), 0);
}

// A colour-only frame (no depth) gets the colour noise the same seed gives a frame with depth,
// byte for byte: depth and colour draw from streams of their own.
TEST_F(SensorNoiseTest, AColourOnlyFrameGetsTheSameColourNoise) {
  const RgbdFrame clean = FloorFrame(1.2);
  const SensorNoiseOptions o = SensorNoiseOptions::Xtion();
  RgbdFrame with_depth = clean, colour_only = clean;
  with_depth.depth = clean.depth.clone();
  with_depth.rgb = clean.rgb.clone();
  colour_only.depth = cv::Mat();
  colour_only.rgb = clean.rgb.clone();
  std::mt19937_64 a(4), b(4);
  ApplySensorNoise(o, a, with_depth);
  ApplySensorNoise(o, b, colour_only);
  EXPECT_TRUE(colour_only.depth.empty());
  EXPECT_GT(cv::norm(with_depth.rgb, clean.rgb, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(with_depth.rgb, colour_only.rgb, cv::NORM_INF), 0);
  EXPECT_EQ(a(), b());  // the caller's generator moved on alike
  RgbdFrame empty;
  EXPECT_THROW(ApplySensorNoise(o, a, empty), Error);
}

TEST_F(SensorNoiseTest, PerfectSensorChangesNothing) {
  RgbdFrame frame = FloorFrame(1.0);
  const cv::Mat before = frame.depth.clone();
  EXPECT_FALSE(SensorNoiseOptions::Perfect().enabled());
  std::mt19937_64 rng(1);
  ApplySensorNoise(SensorNoiseOptions::Perfect(), rng, frame);
  EXPECT_EQ(0, std::memcmp(before.data, frame.depth.data, before.total() * 4));
}

TEST_F(SensorNoiseTest, ColourNoiseHasItsSigma) {
  RgbdFrame frame = FloorFrame(1.0);
  const cv::Mat before = frame.rgb.clone();
  SensorNoiseOptions o;
  o.color_sigma = 4.0;
  std::mt19937_64 rng(2);
  ApplySensorNoise(o, rng, frame);
  cv::Mat diff;
  cv::subtract(frame.rgb, before, diff, cv::noArray(), CV_32FC3);
  cv::Scalar mean, stddev;
  cv::meanStdDev(diff.reshape(1), mean, stddev);
  EXPECT_NEAR(stddev[0], 4.0, 0.4);
}

TEST_F(SensorNoiseTest, InvalidParametersNameTheField) {
  SensorNoiseOptions o;
  o.edge_dropout = 1.5;
  try {
    o.Validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("noise.edge_dropout = 1.5"), std::string::npos) << e.what();
  }
  o = SensorNoiseOptions();
  o.depth_sigma_quadratic = NAN;
  EXPECT_THROW(o.Validate(), Error);
  EXPECT_THROW(SensorNoiseOptions::FromName("kinect"), Error);
  EXPECT_NO_THROW(SensorNoiseOptions::Xtion().Validate());
}

TEST(SensorNoisePresets, PresetFilesLoadAndRefuseUnknownFields) {
  const std::string dir = ::testing::TempDir();
  SensorNoiseOptions fitted = SensorNoiseOptions::Xtion();
  fitted.depth_sigma_quadratic = 0.00107;
  fitted.edge_dropout = 0.093;
  std::ofstream(dir + "/fitted.yaml") << fitted.ToYaml("fitted by a test\non two lines");
  const SensorNoiseOptions back = SensorNoiseOptions::FromName(dir + "/fitted.yaml");
  EXPECT_EQ(back.depth_sigma_quadratic, 0.00107);
  EXPECT_EQ(back.edge_dropout, 0.093);
  EXPECT_EQ(back.baseline, SensorNoiseOptions::Xtion().baseline);
  // Fields left out keep the Xtion-like values; unknown and out-of-range ones are refused by name.
  std::ofstream(dir + "/short.yaml") << "depth_sigma_const: 0.002\n";
  EXPECT_EQ(SensorNoiseOptions::FromName(dir + "/short.yaml").max_range, SensorNoiseOptions::Xtion().max_range);
  std::ofstream(dir + "/typo.yaml") << "sigma: 0.002\n";
  EXPECT_NE(testing::ErrorOf([&] { SensorNoiseOptions::FromName(dir + "/typo.yaml"); }).find("typo.yaml: unknown field 'sigma'"),
            std::string::npos);
  std::ofstream(dir + "/bad.yaml") << "edge_dropout: 1.5\n";
  EXPECT_NE(testing::ErrorOf([&] { SensorNoiseOptions::FromName(dir + "/bad.yaml"); }).find("edge_dropout"), std::string::npos);
  EXPECT_THROW(SensorNoiseOptions::FromName(dir + "/none.yaml"), Error);
}

}  // namespace
}  // namespace seeksim::sim
