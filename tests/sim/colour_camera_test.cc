#include "sim/colour_camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <opencv2/imgproc.hpp>

#include "sim/sensor_noise.h"
#include "tests/support/error_of.h"

namespace seeksim::sim {
namespace {

SensorFrame Flat(int grey, int width = 320, int height = 240) {
  SensorFrame f;
  f.intrinsics = CameraIntrinsics::FromFovy(50 * M_PI / 180, width, height);
  f.rgb = cv::Mat(height, width, CV_8UC3, cv::Scalar::all(grey));
  f.camera = "test";
  return f;
}

// The standard deviation of channel c over the frame.
double ChannelStd(const cv::Mat& rgb, int c) {
  cv::Mat ch;
  cv::extractChannel(rgb, ch, c);
  cv::Scalar mean, sd;
  cv::meanStdDev(ch, mean, sd);
  return sd[0];
}

ColourCameraOptions Noisy() {
  ColourCameraOptions o;
  o.read_noise_r = 1.5, o.read_noise_g = 1.0, o.read_noise_b = 2.5;
  o.shot_noise_r = 0.08, o.shot_noise_g = 0.05, o.shot_noise_b = 0.12;
  return o;
}

TEST(ColourCameraTest, TheDefaultsAreValidAndOff) {
  ColourCameraOptions o;
  o.Validate();
  EXPECT_FALSE(o.enabled());
  SensorFrame f = Flat(100);
  const cv::Mat before = f.rgb.clone();
  ApplyColourCamera(o, 1, nullptr, f);
  EXPECT_EQ(cv::norm(before, f.rgb, cv::NORM_INF), 0);
}

// The noise level function of flat grey patches: per channel, sigma^2 = m^2 read^2 + m shot I.
TEST(ColourCameraTest, FlatPatchesShowTheNoiseLevelFunctionOfEachChannel) {
  const ColourCameraOptions o = Noisy();
  for (int grey : {20, 60, 120, 200}) {
    SensorFrame f = Flat(grey);
    ApplyColourCamera(o, 7 + grey, nullptr, f);
    for (int c = 0; c < 3; ++c) {
      const double expected = o.NoiseSigma(c, grey);
      EXPECT_NEAR(ChannelStd(f.rgb, c), std::sqrt(expected * expected + 1.0 / 12), 0.04 * expected + 0.05)
          << "grey " << grey << " channel " << c;  // + the 8-bit rounding's 1/12
    }
  }
}

// Auto-exposure raises the gain in the dark, and the noise with it: at the exposed level the
// variance is m^2 read^2 + m shot I.
TEST(ColourCameraTest, AutoExposureRaisesTheGainAndTheNoiseInTheDark) {
  ColourCameraOptions o = Noisy();
  o.auto_exposure = true;
  o.exposure_target = 120;
  SensorFrame dark = Flat(30), bright = Flat(120);
  const ColourCameraApplied d = ApplyColourCamera(o, 3, nullptr, dark), b = ApplyColourCamera(o, 3, nullptr, bright);
  EXPECT_NEAR(d.gain, 4.0, 1e-6);
  EXPECT_NEAR(b.gain, 1.0, 1e-6);
  EXPECT_NEAR(cv::mean(dark.rgb)[1], 120, 1.0);  // exposed to the target
  for (int c = 0; c < 3; ++c) {
    const double expected = o.NoiseSigma(c, 120, 4.0);
    EXPECT_NEAR(ChannelStd(dark.rgb, c), expected, 0.05 * expected) << c;
    EXPECT_GT(ChannelStd(dark.rgb, c), 1.5 * ChannelStd(bright.rgb, c)) << c;
  }
}

TEST(ColourCameraTest, AutoExposureFollowsAChangeWithItsLag) {
  ColourCameraOptions o;
  o.auto_exposure = true;
  o.exposure_target = 100;
  o.exposure_lag_s = 0.5;
  ColourCameraState state;
  SensorFrame first = Flat(100);
  first.time = 1.0;
  EXPECT_NEAR(ApplyColourCamera(o, 1, &state, first).gain, 1.0, 1e-9);  // a first frame is settled
  SensorFrame darker = Flat(25);
  darker.time = 1.5;  // one time constant later: 1 - 1/e of the way to 4 in log gain
  const double gain = ApplyColourCamera(o, 2, &state, darker).gain;
  EXPECT_NEAR(std::log(gain), (1 - std::exp(-1.0)) * std::log(4.0), 1e-9);
  EXPECT_NEAR(state.gain, gain, 1e-12);
}

// A step's edge spread (10-90% rise) is 2.563 sigma of the PSF.
TEST(ColourCameraTest, TheEdgeSpreadOfAStepIsThePsfs) {
  for (double sigma : {0.8, 1.5, 2.5}) {
    SensorFrame f = Flat(50);
    f.rgb(cv::Rect(160, 0, 160, 240)).setTo(cv::Scalar::all(200));
    ColourCameraOptions o;
    o.blur_sigma_px = sigma;
    ApplyColourCamera(o, 1, nullptr, f);
    // Subpixel 10% and 90% crossings along row 120.
    auto crossing = [&](double level) {
      for (int u = 100; u < 220; ++u) {
        const double a = f.rgb.at<cv::Vec3b>(120, u)[1], b = f.rgb.at<cv::Vec3b>(120, u + 1)[1];
        if (a <= level && b > level) return u + (level - a) / (b - a);
      }
      return std::nan("");
    };
    EXPECT_NEAR(crossing(50 + 0.9 * 150) - crossing(50 + 0.1 * 150), 2.563 * sigma, 0.3) << sigma;  // the pixel grid's share
  }
}

TEST(ColourCameraTest, GreyWorldWhiteBalanceTakesOutAColourCast) {
  SensorFrame f = Flat(0);
  f.rgb.setTo(cv::Scalar(150, 100, 60));  // a warm cast over a grey scene
  ColourCameraOptions o;
  o.auto_white_balance = true;
  const ColourCameraApplied a = ApplyColourCamera(o, 1, nullptr, f);
  EXPECT_NEAR(a.white_balance[0], 100.0 / 150, 1e-9);
  EXPECT_NEAR(a.white_balance[2], 100.0 / 60, 1e-9);
  const cv::Scalar mean = cv::mean(f.rgb);
  EXPECT_NEAR(mean[0], 100, 1);
  EXPECT_NEAR(mean[2], 100, 1);
}

TEST(ColourCameraTest, VignettingDarkensTheCornersByItsFraction) {
  SensorFrame f = Flat(200);
  ColourCameraOptions o;
  o.vignetting = 0.3;
  ApplyColourCamera(o, 1, nullptr, f);
  EXPECT_NEAR(f.rgb.at<cv::Vec3b>(120, 160)[0], 200, 1);
  EXPECT_NEAR(f.rgb.at<cv::Vec3b>(0, 0)[0], 140, 1);
  EXPECT_NEAR(f.rgb.at<cv::Vec3b>(239, 319)[0], 140, 1);
}

TEST(ColourCameraTest, WhiteBalanceGainsAreDrawnPerFrameFromTheKey) {
  ColourCameraOptions o;
  o.white_balance_sigma = 0.1;
  SensorFrame a = Flat(100), b = Flat(100);
  const ColourCameraApplied wa = ApplyColourCamera(o, 11, nullptr, a), wb = ApplyColourCamera(o, 12, nullptr, b);
  EXPECT_EQ(wa.white_balance[1], 1.0);
  EXPECT_NE(wa.white_balance[0], wb.white_balance[0]);
  EXPECT_NEAR(cv::mean(a.rgb)[0], 100 * wa.white_balance[0], 0.6);
  EXPECT_NEAR(cv::mean(a.rgb)[2], 100 * wa.white_balance[2], 0.6);
}

// A camera turning about its y axis at w rad/s smears a thin bar over f w T pixels.
TEST(ColourCameraTest, MotionBlurSmearsAlongTheFlowForTheExposureTime) {
  SensorFrame f = Flat(0);
  f.rgb(cv::Rect(158, 0, 4, 240)).setTo(cv::Scalar::all(255));
  f.V_C << 0, 0.5, 0, 0, 0, 0;
  ColourCameraOptions o;
  o.exposure_time_s = 0.04;
  const ColourCameraApplied applied = ApplyColourCamera(o, 1, nullptr, f);
  const double expected = f.intrinsics.fx * 0.5 * 0.04;  // at the image centre
  EXPECT_NEAR(applied.motion_blur_px, expected * (1 + std::pow(160 / f.intrinsics.fx, 2)), 0.5);
  int lit = 0;
  for (int u = 0; u < 320; ++u) lit += f.rgb.at<cv::Vec3b>(120, u)[0] > 5;
  EXPECT_NEAR(lit, expected + 4, 3);
  // The light is kept: the bar's energy is spread, not lost.
  EXPECT_NEAR(cv::sum(f.rgb.row(120))[0], 4 * 255, 4 * 255 * 0.05);
}

TEST(ColourCameraTest, JpegLeavesBlocksAndIsDeterministic) {
  SensorFrame a = Flat(90), b = Flat(90);
  ColourCameraOptions o = Noisy();
  o.jpeg_quality = 40;
  ApplyColourCamera(o, 5, nullptr, a);
  ApplyColourCamera(o, 5, nullptr, b);
  EXPECT_EQ(cv::norm(a.rgb, b.rgb, cv::NORM_INF), 0);
  // Compression removes most of the fine noise.
  EXPECT_LT(ChannelStd(a.rgb, 1), 0.8 * o.NoiseSigma(1, 90));
}

TEST(ColourCameraTest, ASeededFrameWithEveryEffectIsByteIdenticalOnRerun) {
  ColourCameraOptions o = Noisy();
  o.blur_sigma_px = 0.7, o.k1 = -0.2, o.k2 = 0.05, o.vignetting = 0.2, o.white_balance_sigma = 0.05;
  o.auto_exposure = true, o.jpeg_quality = 85, o.exposure_time_s = 0.02;
  auto make = [&](std::uint64_t key) {
    SensorFrame f = Flat(0);
    cv::randu(f.rgb, 0, 255);  // the same "scene" each time: cv::randu's default state
    f.V_C << 0.1, 0.2, 0, 0.05, 0, 0;
    ApplyColourCamera(o, key, nullptr, f);
    return f.rgb;
  };
  cv::theRNG().state = 42;
  const cv::Mat a = make(9);
  cv::theRNG().state = 42;
  const cv::Mat b = make(9);
  cv::theRNG().state = 42;
  const cv::Mat c = make(10);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0);
}

TEST(ColourCameraTest, APresetFileCarriesTheColourFields) {
  SensorNoiseOptions o = SensorNoiseOptions::StMc33();
  o.colour = Noisy();
  o.colour.k1 = -0.21;
  o.colour.jpeg_quality = 75;
  o.colour.auto_exposure = true;
  const std::string path = ::testing::TempDir() + "/colour_preset.yaml";
  std::ofstream(path) << o.ToYaml("test");
  const SensorNoiseOptions back = SensorNoiseOptions::Load(path);
  EXPECT_EQ(back.colour.read_noise_b, 2.5);
  EXPECT_EQ(back.colour.k1, -0.21);
  EXPECT_EQ(back.colour.jpeg_quality, 75);
  EXPECT_TRUE(back.colour.auto_exposure);
  EXPECT_TRUE(back.enabled());
  std::ofstream(path) << "k1: 3\n";
  EXPECT_NE(testing::ErrorOf([&] { SensorNoiseOptions::Load(path); }).find("field 'k1'"), std::string::npos);
  std::ofstream(path) << "jpeg_quality: 50.5\n";
  EXPECT_NE(testing::ErrorOf([&] { SensorNoiseOptions::Load(path); }).find("jpeg_quality"), std::string::npos);
  std::ofstream(path) << "read_nosie_r: 1\n";
  EXPECT_NE(testing::ErrorOf([&] { SensorNoiseOptions::Load(path); }).find("read_noise_r"), std::string::npos);  // in the list of known fields
}

}  // namespace
}  // namespace seeksim::sim
