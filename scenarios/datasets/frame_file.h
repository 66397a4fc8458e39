#pragma once
// Captured RGB-D frames read from files into the SensorFrame the renderer produces, so the detectors
// run on real data by the same code path as on simulated frames. One `--frame PATH` names:
//   - an organized PCD (fields x y z, with rgb or rgba and an optional label field, in the camera's
//     optical frame): depth is z; the intrinsics are fitted to the points' projection unless given;
//   - a colour PNG with its 16-bit depth PNG (`depth`, or found beside it: X_rgb.png beside
//     X_depth.png or X_depth_mm.png, or a TUM sequence's associations.txt), or a 16-bit depth PNG
//     alone (a depth-only frame: the colour is uniform grey and `has_colour` false);
//   - a BOP scene folder (scene_camera.json, rgb/ or gray/, depth/): seeksim's own datasets and
//     other BOP datasets; `image` picks the image id (default the first);
//   - a seeksim frame folder (camera.json, rgb.png, depth.png, as `seeksim render` writes it).
// PNG frames take their intrinsics from `K`, from `intrinsics` (PCL's intrinsics.xml, a seeksim
// camera.json, BOP's camera.json, or a JSON/YAML map with fx, fy, cx, cy), or from an
// intrinsics.xml or camera.json beside the file; without any the read fails. The depth scale is in
// depth units per metre (1000 for millimetres, 5000 for TUM, 8000 for the SR305).
// Every refusal names the file and the problem: mismatched sizes, missing intrinsics, an unorganized
// cloud, a depth PNG that is not 16-bit, a cloud that is not a pinhole projection.

#include <array>
#include <optional>
#include <string>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "detector/graph/plane_segmentation.h"
#include "scenarios/datasets/camera_files.h"
#include "sim/rgbd_frame.h"

namespace seeksim::scenarios {

struct FrameFileOptions {
  std::string path;                         // see above
  std::string depth;                        // a colour PNG's depth PNG; empty = found beside it
  std::string intrinsics;                   // intrinsics file; empty = K or one beside the frame
  std::optional<std::array<double, 4>> K;   // fx, fy, cx, cy (pixels)
  double depth_scale = 0;                   // depth units per metre; 0 = the intrinsics file's, else 1000
  int image = -1;                           // BOP scene: image id; -1 = the first
  void Validate() const;
};

struct CapturedFrame {
  sim::SensorFrame frame;    // X_BC is the identity unless `has_pose`
  bool has_pose = false;     // X_BC came from the file (a seeksim frame or dataset, a BOP cam_R_w2c)
  bool has_colour = true;    // false for depth-only frames
  cv::Mat labels;            // CV_32SC1, the file's per-pixel labels (a PCD label field); empty when none
  std::string description;   // what was read, for people: kind, files, intrinsics and where they came from
};

// Reads one frame. Throws seeksim::Error naming the file and the problem.
CapturedFrame ReadFrameFile(const FrameFileOptions& options);

// The segmentation captured frames default to: the simulated frames' options, but regions as curved as
// 0.03 (real depth beyond 1.5 m and the SR305 at any range are too noisy for 0.001: whole walls and
// floors are refused), adjacent coplanar planes merged (5 deg), and the smooth pieces left split into
// planes by RANSAC (a floor and the front standing on it).
detector::graph::SegmentationOptions CapturedFrameSegmentation();


}  // namespace seeksim::scenarios
