#pragma once
// Camera files beside captured frames (frame_file.h): intrinsics and camera poses.
//   - intrinsics: PCL's intrinsics.xml (<rgb> focal lengths and principal point, <depth>
//     z_multiplication_factor), a seeksim camera.json (K, X_BC), BOP's camera.json or any JSON/YAML
//     map with fx, fy, cx, cy and optionally depth_scale in millimetres per depth unit, or the
//     command line's "fx,fy,cx,cy";
//   - a camera pose: a JSON object whose X_BC is 4 rows of 4 numbers (a seeksim camera.json is one).
// Every refusal names the file and the field.

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>

#include "sim/camera_model.h"

namespace seeksim::scenarios {

// What an intrinsics file gives.
struct IntrinsicsFile {
  std::array<double, 4> K{};           // fx, fy, cx, cy (pixels)
  std::optional<double> units_per_m;   // depth scale, when the source states one
  std::optional<Eigen::Isometry3d> X_BC;
  sim::LensDistortion distortion;      // a seeksim camera.json's "distortion" (OpenCV's k1, k2, p1, p2, k3); none otherwise
  std::string source;                  // the file, or "--K"
};

// Bounds of what a camera file may say: focal lengths in (0, 100000] px and a principal point within
// 100000 px of the image's corner; a depth scale of 10 to 100000 units per metre (decimetres to
// hundredths of a millimetre: a 16-bit depth of 1 to 6553 m at most).
inline constexpr double kMaxIntrinsicsPx = 1e5;
inline constexpr double kMinDepthUnitsPerM = 10, kMaxDepthUnitsPerM = 1e5;
// Throws naming `where` unless the four numbers are finite and within the bounds above.
void CheckIntrinsics(const std::array<double, 4>& K, const std::string& where);
// Throws naming `where` (the field or option the scale came from) unless the scale is within the bounds above.
void CheckDepthScale(double units_per_m, const std::string& where);
// An intrinsics file of any kind above, by its extension (.xml is PCL's).
IntrinsicsFile ReadIntrinsicsFile(const std::string& path);
// A camera pose file.
Eigen::Isometry3d ReadCameraPose(const std::string& path);
// "fx,fy,cx,cy" as four numbers with positive focal lengths; throws naming the text otherwise.
std::array<double, 4> ParseIntrinsicsList(const std::string& text);

}  // namespace seeksim::scenarios
