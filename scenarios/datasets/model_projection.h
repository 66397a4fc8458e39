#pragma once
// A PLY model rasterized into a camera's image at the pixel centres, with perspective-correct depth, so
// that a large face seen obliquely leaves no hole for the faces behind it to show through (check-bop's
// reference depth and mask overlap).

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "scenarios/datasets/bop_models.h"
#include "sim/camera_model.h"

namespace seeksim::scenarios {

// The model posed by X_CM (mm), rasterized at the pixel centres (perspective-correct depth, so a large
// face seen obliquely leaves no hole for the faces behind it to show through): the fraction of its
// covered pixels that fall on the (dilated) mask, and its nearest depth per pixel (0 = none).
// Faces within 5 cm of the camera or seen edge-on are not drawn.
double ProjectModel(const PlyModel& model, const Eigen::Isometry3d& X_CM_mm, const sim::CameraIntrinsics& K, const cv::Mat& mask,
                    cv::Mat& zbuf);

}  // namespace seeksim::scenarios
