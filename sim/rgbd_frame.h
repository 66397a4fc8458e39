#pragma once
// Frames of an RGB-D camera. A SensorFrame is what a sensor delivers and all a
// detector or planner receives: colour, depth, intrinsics, the camera's pose
// and the time. An RgbdFrame is a rendered SensorFrame with the simulator's
// per-pixel labels, which only ground truth and scoring read; passed where a
// SensorFrame is wanted, its labels stay behind. Images are row 0 = top row.

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>

#include "sim/camera_model.h"

namespace seeksim::sim {

struct SensorFrame {
  cv::Mat rgb;          // CV_8UC3, R-G-B byte order
  cv::Mat depth;        // CV_32FC1, metres along the optical axis, NaN = no return
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();  // optical frame C in base B
  // The camera's spatial velocity when the frame was taken, in C: angular (rad/s) then linear (m/s).
  Eigen::Matrix<double, 6, 1> V_C = Eigen::Matrix<double, 6, 1>::Zero();
  double time = 0;      // simulated time, seconds
  std::string camera;   // MJCF camera name

  int width() const { return rgb.cols; }
  int height() const { return rgb.rows; }
};

struct RgbdFrame : SensorFrame {
  cv::Mat geom_labels;  // CV_32SC1, model geom id, -1 = background (ground truth)
  cv::Mat body_labels;  // CV_32SC1, model body id of that geom, -1 = background (ground truth)
};

// The part of `frame` inside `roi` (pixels, clipped to the frame), as a frame of its own: the images
// share memory with the original and the principal point moves with the crop, so every pixel
// back-projects to the same ray. Throws when the clipped region is empty.
SensorFrame CropFrame(const SensorFrame& frame, const cv::Rect& roi);

}  // namespace seeksim::sim
