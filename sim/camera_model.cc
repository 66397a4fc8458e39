#include "sim/camera_model.h"

#include <cmath>

#include "sim/check.h"

namespace seeksim::sim {

CameraIntrinsics CameraIntrinsics::FromFovy(double fovy_rad, int width, int height) {
  SEEKSIM_THROW_UNLESS(width > 0 && height > 0,
                       "image size " << width << "x" << height << " must be positive");
  SEEKSIM_THROW_UNLESS(std::isfinite(fovy_rad) && fovy_rad > 0 && fovy_rad < M_PI,
                       "fovy " << fovy_rad << " rad is outside (0, pi)");
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = 0.5 * height / std::tan(0.5 * fovy_rad);
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

Eigen::Matrix3d CameraIntrinsics::K() const {
  Eigen::Matrix3d K;
  K << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return K;
}

double CameraIntrinsics::horizontal_fov() const { return 2 * std::atan(0.5 * width / fx); }
double CameraIntrinsics::vertical_fov() const { return 2 * std::atan(0.5 * height / fy); }

std::optional<Eigen::Vector2d> CameraIntrinsics::Project(const Eigen::Vector3d& p_C) const {
  if (!(p_C.z() > 0)) return std::nullopt;
  return Eigen::Vector2d(fx * p_C.x() / p_C.z() + cx, fy * p_C.y() / p_C.z() + cy);
}

Eigen::Vector2d LensDistortion::Distort(const Eigen::Vector2d& xy) const {
  const double x = xy.x(), y = xy.y(), r2 = x * x + y * y;
  const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return {x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x), y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y};
}

Eigen::Vector2d LensDistortion::Undistort(const Eigen::Vector2d& xy_d) const {
  Eigen::Vector2d xy = xy_d;
  for (int i = 0; i < 50; ++i) {
    // x = (x_d - tangential(x)) / radial(x), the iteration OpenCV's undistortPoints uses.
    const double x = xy.x(), y = xy.y(), r2 = x * x + y * y;
    const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const Eigen::Vector2d tangential(2 * p1 * x * y + p2 * (r2 + 2 * x * x), p1 * (r2 + 2 * y * y) + 2 * p2 * x * y);
    const Eigen::Vector2d next = (xy_d - tangential) / radial;
    const double step = (next - xy).norm();
    xy = next;
    if (step < 1e-12) break;
  }
  return xy;
}

Eigen::Isometry3d MujocoCameraToOptical() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  return X;
}

}  // namespace seeksim::sim
