#pragma once
// A real lens's distortion on rendered frames, and its removal for the detectors.
//
// MuJoCo renders a pinhole image. ApplyLensDistortion remaps it to what a lens with OpenCV's
// radial-tangential distortion (camera_model.h's LensDistortion) would have imaged: each pixel of
// the distorted image looks up, through Undistort, the pinhole pixel of the same ray. A barrel
// lens squeezes a wider field into its image's corners than its centre's focal length gives, so
// the distorted camera's focal length is the render's times LensFocalScale (>= 1, the smallest
// whose border rays all fall inside the render: the lens then sees the render's field): the frame's calibrated intrinsics (K and distortion) then describe it exactly, and
// travel with it to camera.json and the detectors.
//
// Undistorted(frame) is what a detector does with a calibrated camera: it remaps the frame to the
// pinhole image of the same K (no distortion), so Project and Backproject hold again. Frames
// without distortion pass through untouched (their images shared).
//
// The remapping tables depend only on the size, K and coefficients, and are cached.

#include <vector>

#include <opencv2/core.hpp>

#include "sim/rgbd_frame.h"

namespace seeksim::sim {

// The factor (>= 1) by which a lens with `distortion` scales the focal length of a render
// with intrinsics `render` (no distortion of its own), as above.
double LensFocalScale(const CameraIntrinsics& render, const LensDistortion& distortion);

// The intrinsics of the distorted camera made from a render's: K with f scaled by LensFocalScale,
// the same principal point, and `distortion`.
CameraIntrinsics DistortedIntrinsics(const CameraIntrinsics& render, const LensDistortion& distortion);

// Remaps `frame` (a pinhole render: its intrinsics have no distortion) in place to the image of a
// lens with `distortion`: colour bilinear, depth and every image in `labels` nearest (a label or a
// depth is never blended). Its intrinsics become DistortedIntrinsics. Throws when the frame
// already has a distortion or the coefficients are not finite.
void ApplyLensDistortion(const LensDistortion& distortion, SensorFrame& frame, const std::vector<cv::Mat*>& labels = {});

// The frame as the pinhole camera of the same K sees it (above); the frame itself when it has no
// distortion.
SensorFrame Undistorted(const SensorFrame& frame);
// The same for a rendered frame, its labels remapped nearest (training sees what the detector sees).
RgbdFrame Undistorted(const RgbdFrame& frame);

}  // namespace seeksim::sim
