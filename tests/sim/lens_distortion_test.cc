#include "sim/lens_distortion.h"

#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/support/error_of.h"

namespace seeksim::sim {
namespace {

// A webcam-like barrel lens.
LensDistortion Barrel() { return {-0.28, 0.09, 0.0012, -0.0008, -0.01}; }

CameraIntrinsics Render640() { return CameraIntrinsics::FromFovy(50 * M_PI / 180, 640, 480); }

// The intensity-weighted centroid of channel 0.
Eigen::Vector2d Centroid(const cv::Mat& rgb) {
  double su = 0, sv = 0, sw = 0;
  for (int v = 0; v < rgb.rows; ++v) {
    for (int u = 0; u < rgb.cols; ++u) {
      const double w = rgb.at<cv::Vec3b>(v, u)[0];
      su += w * u, sv += w * v, sw += w;
    }
  }
  return {su / sw, sv / sw};
}

TEST(LensDistortionTest, UndistortInvertsDistortWithinAHundredthOfAPixel) {
  const LensDistortion d = Barrel();
  const CameraIntrinsics k = DistortedIntrinsics(Render640(), d);
  double worst = 0;
  for (int v = 0; v < 480; v += 12) {
    for (int u = 0; u < 640; u += 16) {
      // A distorted pixel back to its ray, and the ray projected through the lens again.
      const Eigen::Vector2d xy = d.Undistort({(u - k.cx) / k.fx, (v - k.cy) / k.fy});
      const Eigen::Vector2d again = d.Distort(xy);
      worst = std::max(worst, std::hypot(k.fx * again.x() + k.cx - u, k.fy * again.y() + k.cy - v));
    }
  }
  EXPECT_LT(worst, 0.01);
}

TEST(LensDistortionTest, AgreesWithOpenCvsProjection) {
  const LensDistortion d = Barrel();
  const CameraIntrinsics k = DistortedIntrinsics(Render640(), d);
  std::vector<cv::Point3d> points = {{0.1, -0.05, 1.0}, {-0.3, 0.2, 0.9}, {0.35, 0.25, 0.8}};
  std::vector<cv::Point2d> projected;
  cv::Matx33d K(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const std::array<double, 5> c = d.coefficients();
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, std::vector<double>(c.begin(), c.end()), projected);
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d xy = d.Distort({points[i].x / points[i].z, points[i].y / points[i].z});
    EXPECT_NEAR(k.fx * xy.x() + k.cx, projected[i].x, 1e-6);
    EXPECT_NEAR(k.fy * xy.y() + k.cy, projected[i].y, 1e-6);
  }
}

TEST(LensDistortionTest, ABarrelLensSqueezesTheRendersFieldSoItsFocalLengthGrows) {
  const double s = LensFocalScale(Render640(), Barrel());
  EXPECT_GT(s, 1.0);
  EXPECT_LT(s, 1.4);
  EXPECT_DOUBLE_EQ(LensFocalScale(Render640(), LensDistortion{0.1, 0, 0, 0, 0}), 1.0);  // pincushion: inside already
  EXPECT_DOUBLE_EQ(LensFocalScale(Render640(), {}), 1.0);
}

// A dot drawn in the pinhole render lands, after the lens, where the calibration projects its ray;
// undistorting with the calibration brings it to the pinhole projection of the frame's K. The image's
// two bilinear resamplings shift a blob's centroid by a tenth of a pixel; the rays themselves round
// trip to 0.01 px (UndistortInvertsDistortWithinAHundredthOfAPixel).
TEST(LensDistortionTest, ARemappedDotLandsWhereTheCalibrationProjectsIt) {
  const CameraIntrinsics render = Render640();
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.25, 0.18, 1.0), Eigen::Vector3d(-0.3, -0.2, 1.0), Eigen::Vector3d(0.02, 0.01, 1.0)}) {
    SensorFrame frame;
    frame.intrinsics = render;
    frame.rgb = cv::Mat(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
    const Eigen::Vector2d at = *render.Project(p);
    cv::circle(frame.rgb, cv::Point(static_cast<int>(std::lround(at.x() * 16)), static_cast<int>(std::lround(at.y() * 16))), 5 * 16,
               cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA, 4);
    const Eigen::Vector2d drawn = Centroid(frame.rgb);
    ApplyLensDistortion(Barrel(), frame);
    const CameraIntrinsics& k = frame.intrinsics;
    ASSERT_TRUE(k.distortion.any());
    const Eigen::Vector2d xy = k.distortion.Distort({p.x() / p.z(), p.y() / p.z()});
    const Eigen::Vector2d expected(k.fx * xy.x() + k.cx, k.fy * xy.y() + k.cy);
    EXPECT_LT((Centroid(frame.rgb) - expected).norm(), 0.3) << "dot at " << at.transpose();  // the lens squeezes the dot a little
    const SensorFrame pinhole = Undistorted(frame);
    EXPECT_FALSE(pinhole.intrinsics.distortion.any());
    const Eigen::Vector2d back = *pinhole.intrinsics.Project(p);
    // The dot's drawn centroid sits off its projection by the drawing's own rounding: compare the shifts.
    EXPECT_LT((Centroid(pinhole.rgb) - back - (drawn - at) * pinhole.intrinsics.fx / render.fx).norm(), 0.15) << "dot at " << at.transpose();
  }
}

TEST(LensDistortionTest, DepthAndLabelsMoveWithTheColourAndAreNeverBlended) {
  SensorFrame frame;
  frame.intrinsics = Render640();
  frame.rgb = cv::Mat(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  frame.depth = cv::Mat(480, 640, CV_32FC1, cv::Scalar(2.0f));
  cv::Mat labels(480, 640, CV_32SC1, cv::Scalar(-1));
  const cv::Rect box(400, 300, 120, 90);
  frame.rgb(box).setTo(cv::Scalar(255, 255, 255));
  frame.depth(box).setTo(1.0f);
  labels(box).setTo(7);
  ApplyLensDistortion(Barrel(), frame, {&labels});
  int mismatched = 0;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      const float z = frame.depth.at<float>(v, u);
      const int l = labels.at<int>(v, u);
      ASSERT_TRUE(z == 1.0f || z == 2.0f) << z;
      ASSERT_TRUE(l == 7 || l == -1) << l;
      if ((z == 1.0f) != (l == 7)) ++mismatched;
    }
  }
  EXPECT_EQ(mismatched, 0);
  EXPECT_GT(cv::countNonZero(labels == 7), 5000);
}

// Each pixel of a distorted (then undistorted) frame takes the depth and labels of the one pixel its
// ray comes from: a label naming its pixel (v * 640 + u) lands where the calibration says, to the
// nearest pixel; a pixel whose ray leaves the image gets NaN depth and label -1.
TEST(LensDistortionTest, EachPixelTakesItsSourcePixelsDepthAndLabels) {
  RgbdFrame frame;
  frame.intrinsics = Render640();
  frame.rgb = cv::Mat(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  frame.depth.create(480, 640, CV_32FC1);
  frame.geom_labels.create(480, 640, CV_32SC1);
  frame.body_labels.create(480, 640, CV_32SC1);
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      frame.geom_labels.at<int>(v, u) = v * 640 + u, frame.body_labels.at<int>(v, u) = (v * 640 + u) / 7;
      frame.depth.at<float>(v, u) = 1.0f + 0.001f * u;
    }
  }
  const CameraIntrinsics render = frame.intrinsics;
  ApplyLensDistortion(Barrel(), frame, {&frame.geom_labels, &frame.body_labels});
  const CameraIntrinsics& k = frame.intrinsics;
  double worst = 0;
  for (int v = 0; v < 480; v += 3) {
    for (int u = 0; u < 640; u += 3) {
      const int l = frame.geom_labels.at<int>(v, u);
      ASSERT_GE(l, 0) << u << "," << v;  // the distorted camera sees only the render's field
      ASSERT_EQ(frame.body_labels.at<int>(v, u), l / 7);
      ASSERT_EQ(frame.depth.at<float>(v, u), 1.0f + 0.001f * (l % 640));
      const Eigen::Vector2d xy = k.distortion.Undistort({(u - k.cx) / k.fx, (v - k.cy) / k.fy});
      const Eigen::Vector2d source(render.fx * xy.x() + render.cx, render.fy * xy.y() + render.cy);
      worst = std::max(worst, (source - Eigen::Vector2d(l % 640, l / 640)).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LE(worst, 0.5 + 1e-3);
  const RgbdFrame pinhole = Undistorted(frame);
  const int centre = pinhole.geom_labels.at<int>(240, 320);
  EXPECT_NEAR(centre % 640, 320, 1);
  EXPECT_NEAR(centre / 640, 240, 1);
  EXPECT_EQ(pinhole.body_labels.at<int>(240, 320), centre / 7);
  // A pincushion lens images less than its pinhole sees: the pinhole's corners have no source.
  RgbdFrame pincushion = frame;
  pincushion.intrinsics.distortion = {0.3, 0, 0, 0, 0};
  const RgbdFrame wide = Undistorted(pincushion);
  EXPECT_TRUE(std::isnan(wide.depth.at<float>(0, 0)));
  EXPECT_EQ(wide.geom_labels.at<int>(0, 0), -1);
  EXPECT_EQ(wide.body_labels.at<int>(0, 0), -1);
  EXPECT_GE(wide.geom_labels.at<int>(240, 320), 0);
}

TEST(LensDistortionTest, RefusesAFrameDistortedTwiceAndNonFiniteCoefficients) {
  SensorFrame frame;
  frame.intrinsics = Render640();
  frame.rgb = cv::Mat(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  ApplyLensDistortion(Barrel(), frame);
  EXPECT_NE(testing::ErrorOf([&] { ApplyLensDistortion(Barrel(), frame); }).find("distorted already"), std::string::npos);
  SensorFrame other;
  other.intrinsics = Render640();
  other.rgb = cv::Mat(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  EXPECT_NE(testing::ErrorOf([&] { ApplyLensDistortion({NAN, 0, 0, 0, 0}, other); }).find("not finite"), std::string::npos);
}

}  // namespace
}  // namespace seeksim::sim
