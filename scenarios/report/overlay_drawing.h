#pragma once
// Drawing base-frame geometry over a rendered frame (BGR images, the frame's
// intrinsics and camera pose): the overlays of `seeksim detect` and the
// interaction's feedback view.

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "sim/rgbd_frame.h"

namespace seeksim::scenarios {

// The pixel of p_B, empty when it is behind the camera.
std::optional<cv::Point> ProjectToImage(const sim::SensorFrame& frame, const Eigen::Vector3d& p_B);
// A 3D segment; skipped when an end is behind the camera.
void Line3d(cv::Mat& image, const sim::SensorFrame& frame, const Eigen::Vector3d& a_B, const Eigen::Vector3d& b_B,
            const cv::Scalar& colour, int thickness);
// The 12 edges of an axis-aligned box (centre, full size) in the base frame.
void Box3d(cv::Mat& image, const sim::SensorFrame& frame, const Eigen::Vector3d& centre_B, const Eigen::Vector3d& size,
           const cv::Scalar& colour, int thickness);
// Text on a dark backing, its top-left corner at `at`.
void Label(cv::Mat& image, const std::string& text, cv::Point at, const cv::Scalar& colour, double scale = 0.5);

}  // namespace seeksim::scenarios
