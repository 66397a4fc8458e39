#pragma once
// Writing RgbdFrames to disk in the project's formats:
//   rgb.png     8-bit RGB
//   depth.png   16-bit millimetres along the optical axis, 0 = invalid
//               (depths beyond 65.535 m are written as 0)
//   labels.png  16-bit model geom id + 1, 0 = background
//   cloud.pcd   binary PCD, organized, base frame (x forward, y left, z up)
//   camera.json K, X_BC, size, simulated time, plus caller metadata (seed, scene, ...)
// Every file is written through sim/files.h, so a reader never sees a half-written file.

#include <nlohmann/json.hpp>
#include <string>

#include "sim/files.h"
#include "sim/rgbd_frame.h"

namespace seeksim::sim {

inline constexpr int kCameraJsonSchemaVersion = 1;

// Converts depth (metres, NaN invalid) to 16-bit millimetres (0 invalid).
cv::Mat DepthToMillimetres(const cv::Mat& depth);
// Encodes geom labels (-1 background) as 16-bit id + 1.
cv::Mat LabelsToPng16(const cv::Mat& geom_labels);

// A matrix as a JSON array of its rows.
nlohmann::json MatrixRowsJson(const Eigen::MatrixXd& m);
// A 3-vector as [x, y, z].
nlohmann::json VectorJson(const Eigen::Vector3d& v);

// The camera.json object for a frame: schema_version, camera, width, height,
// K (row-major 3x3), X_BC (row-major 4x4), time_s; `metadata` is merged in.
nlohmann::json CameraJson(const RgbdFrame& frame, const nlohmann::json& metadata);

struct WrittenFrame {
  std::string rgb, depth, labels, cloud, camera;  // paths
};
// Writes the five files into `directory` (created if needed). Throws naming
// the path on failure.
WrittenFrame WriteFrame(const RgbdFrame& frame, const std::string& directory,
                        const nlohmann::json& metadata, bool with_cloud = true);

// Images for people to look at: depth as a colour map (near = warm,
// invalid = black, scaled to the frame's own range) and labels in a distinct
// colour per geom (background black). Both BGR, for cv::imwrite.
cv::Mat DepthPreview(const cv::Mat& depth);
cv::Mat LabelPreview(const cv::Mat& geom_labels);

}  // namespace seeksim::sim
