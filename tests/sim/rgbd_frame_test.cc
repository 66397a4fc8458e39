#include "sim/rgbd_frame.h"

#include <gtest/gtest.h>

#include "sim/check.h"

namespace seeksim::sim {
namespace {

TEST(RgbdFrameTest, ACropBackProjectsEveryPixelToTheSamePoint) {
  RgbdFrame f;
  f.intrinsics = CameraIntrinsics::FromFovy(45 * M_PI / 180, 64, 48);
  f.rgb = cv::Mat(48, 64, CV_8UC3, cv::Scalar(1, 2, 3));
  f.depth = cv::Mat(48, 64, CV_32FC1);
  for (int v = 0; v < 48; ++v)
    for (int u = 0; u < 64; ++u) f.depth.at<float>(v, u) = 1.0f + 0.01f * u + 0.001f * v;
  const SensorFrame c = CropFrame(f, cv::Rect(10, 5, 30, 20));  // the labels stay behind
  ASSERT_EQ(c.width(), 30);
  ASSERT_EQ(c.height(), 20);
  EXPECT_EQ(c.intrinsics.width, 30);
  const Eigen::Vector3d a = f.intrinsics.Backproject(25, 17, f.depth.at<float>(17, 25));
  const Eigen::Vector3d b = c.intrinsics.Backproject(15, 12, c.depth.at<float>(12, 15));
  EXPECT_TRUE(a.isApprox(b, 1e-12)) << a.transpose() << " vs " << b.transpose();
  // A region partly outside is clipped; one wholly outside is an error.
  EXPECT_EQ(CropFrame(f, cv::Rect(50, 40, 100, 100)).width(), 14);
  EXPECT_THROW(CropFrame(f, cv::Rect(100, 100, 10, 10)), Error);
}

}  // namespace
}  // namespace seeksim::sim
