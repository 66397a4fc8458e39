#pragma once
// Pinhole intrinsics of a MuJoCo camera rendered at a given size, in the
// OpenCV optical frame (x right, y down, z forward; pixel (0,0) = top-left).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

namespace seeksim::sim {

struct CameraIntrinsics {
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0;  // pixels
  double cx = 0, cy = 0;  // pixels, for integer pixel indices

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
