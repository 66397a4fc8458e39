#pragma once
// Reading back a dataset that `seeksim generate` wrote (bop_dataset.h): its
// request (scenario, seed, ...), objects, and each frame as an RgbdFrame (RGB,
// metric depth, K, X_BC) with its ground-truth objects, for training and
// evaluating on stored data instead of frames rendered on the fly.

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "sim/rgbd_frame.h"

namespace seeksim::scenarios {

// A BOP pose: a row-major rotation (9 numbers) and a translation in millimetres (3), as metres.
// Throws naming `where` unless both are finite numbers of those sizes and the rotation is one.
Eigen::Isometry3d ParseBopPose(const nlohmann::json& R, const nlohmann::json& t_mm, const std::string& where);

struct BopObjectInstance {
  std::string name;                 // objects.json name of its obj_id
  Eigen::Isometry3d X_BM;           // its model (link) frame in the base frame
  cv::Mat mask;                     // 255 where it is visible
  int visible_pixels = 0;
};

struct BopFrame {
  int index = 0;
  sim::RgbdFrame frame;             // rgb, depth (NaN = no return), intrinsics, X_BC; no labels
  std::vector<BopObjectInstance> objects;  // the ones in view (some may be wholly hidden)
};

class BopReader {
 public:
  // Throws naming the directory and file when it is not a complete dataset.
  explicit BopReader(const std::string& dir);
  const nlohmann::json& request() const { return request_; }  // dataset.json
  int frames() const { return frames_; }
  // Frame `index`, with the masks of its objects when `masks`.
  // Malformed entries (a missing field, a field of the wrong kind) are errors naming the frame.
  BopFrame Frame(int index, bool masks = false) const;

 private:
  BopFrame ReadFrame(int index, bool masks) const;
  std::string dir_, scene_;
  nlohmann::json request_, objects_, camera_, gt_;
  int frames_ = 0;
};

}  // namespace seeksim::scenarios
