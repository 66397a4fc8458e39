#include "scenarios/trials/colour_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/support/error_of.h"

namespace seeksim::scenarios {
namespace {

// A frame of 8 x 6 flat patches, dark and bright in a checkerboard (so each edge has contrast
// >= 40), every level its own, 8x supersampled and box-filtered as a render's pixels integrate.
sim::SensorFrame Patches(double shift) {
  constexpr int kW = 640, kH = 480, kSuper = 4;
  cv::Mat fine(kH * kSuper, kW * kSuper, CV_8UC3);
  for (int y = 0; y < fine.rows; ++y) {
    for (int x = 0; x < fine.cols; ++x) {
      // Patch edges a little off the pixel grid, and not quite vertical.
      const double px = x / double(kSuper) + shift + 0.02 * y / kSuper, py = y / double(kSuper) + shift;
      const int i = static_cast<int>(px / 84) % 8, j = static_cast<int>(py / 84) % 6, n = j * 8 + i;
      const int level = (i + j) % 2 == 0 ? 20 + 4 * (n / 2) : 130 + 4 * (n / 2);
      fine.at<cv::Vec3b>(y, x) = cv::Vec3b(level, std::min(255, level + 10), std::max(0, level - 10));
    }
  }
  sim::SensorFrame f;
  cv::resize(fine, f.rgb, cv::Size(kW, kH), 0, 0, cv::INTER_AREA);
  f.intrinsics = sim::CameraIntrinsics::FromFovy(M_PI / 3, kW, kH);
  f.camera = "patches";
  return f;
}

sim::ColourCameraOptions Known() {
  sim::ColourCameraOptions o;
  o.read_noise_r = 1.2, o.read_noise_g = 0.9, o.read_noise_b = 1.8;
  o.shot_noise_r = 0.04, o.shot_noise_g = 0.025, o.shot_noise_b = 0.06;
  o.blur_sigma_px = 1.1;
  return o;
}

std::vector<sim::SensorFrame> Simulated(const sim::ColourCameraOptions& o, std::vector<std::uint64_t> keys, double shift) {
  std::vector<sim::SensorFrame> frames;
  for (std::uint64_t key : keys) {
    sim::SensorFrame f = Patches(shift);
    sim::ApplyColourCamera(o, key, nullptr, f);
    frames.push_back(f);
  }
  return frames;
}

TEST(ColourFitTest, RecoversTheParametersOfAFrameSimulatedWithKnownOnes) {
  const sim::ColourCameraOptions known = Known();
  const ColourFit fit = FitColourCamera(Simulated(known, {1, 2}, 0.3), Simulated(known, {3}, 0.55));
  const sim::ColourCameraOptions& m = fit.fitted;
  // sigma^2 = read^2 + shot I has a valley of near-equal fits; the NLF itself is what must match.
  for (int c = 0; c < 3; ++c) {
    for (double level : {30.0, 100.0, 200.0}) {
      EXPECT_NEAR(m.NoiseSigma(c, level), known.NoiseSigma(c, level), 0.12 * known.NoiseSigma(c, level)) << c << " at " << level;
    }
  }
  EXPECT_NEAR(m.blur_sigma_px, known.blur_sigma_px, 0.15);
  EXPECT_EQ(m.jpeg_quality, 0);
  ASSERT_TRUE(fit.holdout.has_value());
  EXPECT_LT(fit.holdout_nlf_error_max, 0.2);
  EXPECT_LT(fit.edge_spread_error_px, 0.2);
  EXPECT_GT(fit.measured.edges, 100);
}

TEST(ColourFitTest, FindsTheJpegQualityTheFramesWereSavedAt) {
  for (int quality : {35, 60, 85}) {
    sim::ColourCameraOptions known = Known();
    known.jpeg_quality = quality;
    const ColourMeasurement m = MeasureColour(Simulated(known, {4, 5}, 0.3));
    EXPECT_GT(m.blockiness, 1.04) << quality;
    EXPECT_NEAR(m.jpeg_quality, quality, 3) << quality;
  }
  const ColourMeasurement raw = MeasureColour(Simulated(Known(), {4}, 0.3));
  EXPECT_LT(raw.blockiness, 1.04);
  EXPECT_EQ(raw.jpeg_quality, 0);
}

TEST(ColourFitTest, AFrameWithoutEdgesOrFlatBlocksIsAnErrorThatSaysWhy) {
  sim::SensorFrame flat;
  flat.rgb = cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(128));
  flat.intrinsics = sim::CameraIntrinsics::FromFovy(1.0, 320, 240);
  EXPECT_NE(testing::ErrorOf([&] { FitColourCamera({flat}); }).find("strong straight edges found"), std::string::npos);
  sim::SensorFrame saturated = flat;
  saturated.rgb = cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(255));
  EXPECT_NE(testing::ErrorOf([&] { FitColourCamera({saturated}); }).find("unclipped"), std::string::npos);
  EXPECT_NE(testing::ErrorOf([&] { FitColourCamera({}); }).find("no frames"), std::string::npos);
}

// The real Kinect-class frames of ../shared/real/: the fit runs and gives a webcam's numbers.
TEST(ColourFitTest, FitsTheRealKinectColourFrames) {
  const std::filesystem::path dir = std::filesystem::path(SEEKSIM_SOURCE_DIR) / "../shared/real/pcl_kinect_grabber";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << dir << " is absent: the real frames are not on this machine";
  std::vector<sim::SensorFrame> frames;
  for (const char* t : {"frame_20121214T142255.814212", "frame_20121214T142256.068683"}) {
    cv::Mat bgr = cv::imread((dir / (std::string(t) + "_rgb.png")).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(bgr.empty());
    sim::SensorFrame f;
    cv::cvtColor(bgr, f.rgb, cv::COLOR_BGR2RGB);
    f.intrinsics = sim::CameraIntrinsics::FromFovy(1.0, f.rgb.cols, f.rgb.rows);
    frames.push_back(f);
  }
  const ColourFit fit = FitColourCamera(frames);
  EXPECT_GT(fit.fitted.blur_sigma_px, 0.3);  // the Kinect's colour is visibly soft
  EXPECT_LT(fit.fitted.blur_sigma_px, 1.5);
  EXPECT_GT(fit.fitted.read_noise_g, 0.1);
  EXPECT_EQ(fit.fitted.jpeg_quality, 0);  // Bayer over USB, demosaiced: never compressed
}

}  // namespace
}  // namespace seeksim::scenarios
