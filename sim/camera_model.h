#pragma once
// Intrinsics of a camera at a given size, in the OpenCV optical frame (x right,
// y down, z forward; pixel (0,0) = top-left): a pinhole K and, for a real lens,
// OpenCV's radial-tangential distortion (k1, k2, p1, p2, k3). A MuJoCo render is
// a pure pinhole; a colour camera model with a lens (sim/colour_camera.h) remaps
// it and the frame carries the distortion. Project and Backproject are the
// pinhole's: detectors undistort a distorted frame first (sim/lens_distortion.h).

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

namespace seeksim::sim {

// OpenCV's distortion of normalized image coordinates (x, y) = (X/Z, Y/Z):
//   r^2 = x^2 + y^2, radial = 1 + k1 r^2 + k2 r^4 + k3 r^6,
//   x_d = x radial + 2 p1 x y + p2 (r^2 + 2 x^2), y_d = y radial + p1 (r^2 + 2 y^2) + 2 p2 x y.
struct LensDistortion {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;

  bool any() const { return k1 != 0 || k2 != 0 || p1 != 0 || p2 != 0 || k3 != 0; }
  // The five coefficients in OpenCV's order.
  std::array<double, 5> coefficients() const { return {k1, k2, p1, p2, k3}; }
  // The distorted normalized coordinates of undistorted ones.
  Eigen::Vector2d Distort(const Eigen::Vector2d& xy) const;
  // The inverse of Distort by fixed-point iteration (to 1e-12 or 50 steps); exact to well below
  // 0.01 px for the distortions of real lenses inside their image.
  Eigen::Vector2d Undistort(const Eigen::Vector2d& xy_d) const;
};

struct CameraIntrinsics {
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0;  // pixels
  double cx = 0, cy = 0;  // pixels, for integer pixel indices
  LensDistortion distortion;  // none for a render; Project/Backproject ignore it

  // From MuJoCo's vertical field of view: f = (H/2) / tan(fovy/2), equal in x
  // and y; cx = (W-1)/2, cy = (H-1)/2. Throws on non-positive sizes or a fovy
  // outside (0, pi).
  static CameraIntrinsics FromFovy(double fovy_rad, int width, int height);

  Eigen::Matrix3d K() const;
  double horizontal_fov() const;  // radians
  double vertical_fov() const;    // radians

  // Projects p_C (optical frame) to continuous pixel coordinates; empty when
  // the point is not in front of the camera.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& p_C) const;
  // The optical-frame point at pixel (u, v) with depth z along the optical axis.
  Eigen::Vector3d Backproject(double u, double v, double z) const {
    return Eigen::Vector3d((u - cx) * z / fx, (v - cy) * z / fy, z);
  }
};

// Rotation from MuJoCo's camera frame (x right, y up, looking along -z) to the
// optical frame: X_B_optical = X_B_mujoco * MujocoCameraToOptical().
Eigen::Isometry3d MujocoCameraToOptical();

}  // namespace seeksim::sim
