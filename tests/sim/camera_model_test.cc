#include "sim/camera_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/check.h"

namespace seeksim::sim {
namespace {

TEST(CameraModelTest, FocalLengthFromFovyAndCentreForIntegerPixels) {
  const CameraIntrinsics k = CameraIntrinsics::FromFovy(M_PI / 2, 640, 480);
  EXPECT_DOUBLE_EQ(k.fy, 240.0);  // (H/2) / tan(45 deg)
  EXPECT_DOUBLE_EQ(k.fx, k.fy);
  EXPECT_DOUBLE_EQ(k.cx, 319.5);
  EXPECT_DOUBLE_EQ(k.cy, 239.5);
  EXPECT_NEAR(k.vertical_fov(), M_PI / 2, 1e-12);
  const Eigen::Matrix3d K = k.K();
  EXPECT_DOUBLE_EQ(K(0, 2), 319.5);
  EXPECT_DOUBLE_EQ(K(2, 2), 1.0);
}

TEST(CameraModelTest, XtionFovyGives58DegreesHorizontal) {
  const CameraIntrinsics k = CameraIntrinsics::FromFovy(45.1 * M_PI / 180, 640, 480);
  EXPECT_NEAR(k.horizontal_fov() * 180 / M_PI, 58.0, 0.1);
}

TEST(CameraModelTest, ProjectAndBackprojectAreInverse) {
  const CameraIntrinsics k = CameraIntrinsics::FromFovy(0.8, 320, 240);
  const Eigen::Vector3d p(0.1, -0.2, 1.7);
  const auto uv = k.Project(p);
  ASSERT_TRUE(uv.has_value());
  EXPECT_TRUE(k.Backproject(uv->x(), uv->y(), p.z()).isApprox(p, 1e-12));
  EXPECT_FALSE(k.Project(Eigen::Vector3d(0, 0, -1)).has_value());
}

TEST(CameraModelTest, RejectsBadSizesAndFov) {
  EXPECT_THROW(CameraIntrinsics::FromFovy(0.8, 0, 240), Error);
  EXPECT_THROW(CameraIntrinsics::FromFovy(NAN, 320, 240), Error);
  EXPECT_THROW(CameraIntrinsics::FromFovy(M_PI, 320, 240), Error);
}

TEST(CameraModelTest, OpticalFrameLooksAlongMujocoMinusZ) {
  const Eigen::Isometry3d X = MujocoCameraToOptical();
  // Optical +z (forward) is MuJoCo camera -z; optical +y (down) is MuJoCo -y.
  EXPECT_TRUE((X.linear() * Eigen::Vector3d::UnitZ()).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE((X.linear() * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitY()));
}

}  // namespace
}  // namespace seeksim::sim
