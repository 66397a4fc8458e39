#include "sim/fault_injection.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/check.h"
#include "sim/sensor_noise.h"

namespace seeksim::sim {
namespace {

RgbdFrame Flat(double z, unsigned char grey) {
  RgbdFrame f;
  f.rgb = cv::Mat(120, 160, CV_8UC3, cv::Scalar(grey, grey, grey));
  f.depth = cv::Mat(120, 160, CV_32FC1, cv::Scalar(z));
  return f;
}

TEST(FaultInjectionTest, EveryFaultIsNamedAndRangeChecked) {
  FaultOptions f;
  EXPECT_EQ(FaultOptions::Names().size(), 8u);
  for (const std::string& n : FaultOptions::Names()) EXPECT_NO_THROW(f.Get(n)) << n;
  f.Set("dropped_frame", 0.25);
  EXPECT_EQ(f.dropped_frame, 0.25);
  EXPECT_EQ(f.Get("dropped_frame"), 0.25);
  try {
    f.Set("depth_drop", 0.1, "s.yaml: faults");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown fault 'depth_drop'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("depth_dropout"), std::string::npos) << e.what();
  }
  EXPECT_THROW(f.Set("luminosity", 0.05), Error);   // down to a tenth, not below
  EXPECT_THROW(f.Set("depth_dropout", 1.5), Error);
  EXPECT_THROW(f.Set("colour_noise", NAN), Error);
  f.luminosity = -1;
  EXPECT_THROW(f.Validate(), Error);
}

TEST(FaultInjectionTest, DepthDropoutDropsThatFractionOfValidPixels) {
  FaultOptions f;
  f.Set("depth_dropout", 0.3);
  RgbdFrame frame = Flat(1.0, 100);
  std::mt19937_64 rng(4);
  ApplyFrameFaults(f, rng, frame);
  int dropped = 0;
  for (int v = 0; v < frame.depth.rows; ++v) {
    for (int u = 0; u < frame.depth.cols; ++u) dropped += !std::isfinite(frame.depth.at<float>(v, u));
  }
  EXPECT_NEAR(dropped / double(frame.depth.total()), 0.3, 0.02);
}

// A colour-only camera's frame has no depth: its depth faults have nothing to act on and draw
// nothing, its colour faults act as on any frame; a frame with no colour image is an error.
TEST(FaultInjectionTest, AColourOnlyFrameTakesItsColourFaultsAlone) {
  FaultOptions f;
  f.Set("depth_dropout", 0.3);
  f.Set("colour_noise", 20);
  RgbdFrame frame = Flat(1.0, 64);
  const cv::Mat before = frame.rgb.clone();
  frame.depth = cv::Mat();
  std::mt19937_64 rng(4);
  ApplyFrameFaults(f, rng, frame);
  EXPECT_TRUE(frame.depth.empty());
  EXPECT_GT(cv::norm(frame.rgb, before, cv::NORM_INF), 0.0);
  RgbdFrame no_colour = Flat(1.0, 64);
  no_colour.rgb = cv::Mat();
  EXPECT_THROW(ApplyFrameFaults(f, rng, no_colour), Error);
}

TEST(FaultInjectionTest, NoiseScalesAsAskedAndIsSeeded) {
  FaultOptions f;
  f.Set("depth_noise_scale", 10);
  f.Set("colour_noise", 20);
  RgbdFrame a = Flat(2.0, 128), b = Flat(2.0, 128);
  std::mt19937_64 ra(9), rb(9);
  ApplyFrameFaults(f, ra, a);
  ApplyFrameFaults(f, rb, b);
  EXPECT_EQ(cv::norm(a.depth, b.depth, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.rgb, b.rgb, cv::NORM_INF), 0.0);
  cv::Scalar mean, sd;
  cv::meanStdDev(a.depth, mean, sd);
  const double xtion_sigma = SensorNoiseOptions::Xtion().DepthSigma(2.0);
  EXPECT_NEAR(sd[0], 10 * xtion_sigma, 0.1 * 10 * xtion_sigma);
  cv::Mat grey;
  a.rgb.reshape(1).convertTo(grey, CV_64F);
  cv::meanStdDev(grey, mean, sd);
  EXPECT_NEAR(sd[0], 20, 1.0);
  EXPECT_NEAR(mean[0], 128, 0.5);
}

TEST(FaultInjectionTest, DroppedFramesAndDetectorExceptionsComeAtTheirRates) {
  FaultOptions f;
  f.Set("dropped_frame", 0.2);
  f.Set("detector_exception", 0.5);
  std::mt19937_64 rng(1);
  int dropped = 0, thrown = 0;
  for (int i = 0; i < 4000; ++i) {
    dropped += DrawDroppedFrame(f, rng);
    try {
      MaybeThrowDetectorFault(f, rng);
    } catch (const InjectedFault& e) {  // its own kind: not a seeksim::Error, which means misuse
      ++thrown;
      EXPECT_STREQ(e.what(), "injected detector exception");
    }
  }
  EXPECT_NEAR(dropped / 4000.0, 0.2, 0.02);
  EXPECT_NEAR(thrown / 4000.0, 0.5, 0.03);
  // No faults: no draws at all (results without faults do not change).
  FaultOptions none;
  std::mt19937_64 r1(3), r2(3);
  EXPECT_FALSE(DrawDroppedFrame(none, r1));
  EXPECT_NO_THROW(MaybeThrowDetectorFault(none, r1));
  RgbdFrame frame = Flat(1.0, 50);
  ApplyFrameFaults(none, r1, frame);
  EXPECT_EQ(r1(), r2());
}

}  // namespace
}  // namespace seeksim::sim
