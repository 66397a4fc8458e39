#pragma once
// Writing RgbdFrames to disk in the project's formats:
//   rgb.png     8-bit RGB
//   depth.png   16-bit millimetres along the optical axis, 0 = invalid
//               (depths beyond 65.535 m are written as 0)
//   labels.png  16-bit model geom id + 1, 0 = background
//   cloud.pcd   binary PCD, organized, base frame (x forward, y left, z up)
//   camera.json K, X_BC, size, simulated time, plus caller metadata (seed, scene, ...)
// Every file is written under a temporary name and renamed, so a reader never
// sees a half-written file.

#include <nlohmann/json.hpp>
#include <string>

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

// Atomic writes used by every output of the project: the file is written under a temporary name
// (beside it, or in `tmp_dir` on the same file system, which long runs keep out of their outputs)
// and renamed into place.
void WriteImageAtomically(const cv::Mat& image, const std::string& path, const std::string& tmp_dir = "");
void WriteTextAtomically(const std::string& text, const std::string& path, const std::string& tmp_dir = "");
// A whole file's bytes, and a JSON file with its keys in file order; both throw naming the file
// (and the parser's message).
std::string ReadTextFile(const std::string& path);
nlohmann::ordered_json ReadJsonFile(const std::string& path);

// The temporary name those writes use for `path`.
std::string TemporaryPath(const std::string& path, const std::string& tmp_dir, const std::string& suffix);

}  // namespace seeksim::sim
