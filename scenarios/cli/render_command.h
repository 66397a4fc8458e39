#pragma once
// `seeksim render`: one frame of one camera of a scene, written to a directory.

#include <cstdint>
#include <string>

#include "sim/frame_io.h"

namespace seeksim::scenarios {

struct RenderRequest {
  std::string scene;          // shipped scene name or MJCF path
  std::string camera;         // empty = the scene's robot camera
  int width = 640;
  int height = 480;
  std::uint64_t seed = 0;
  std::string noise;          // a preset (sim::NoisePresets) or a preset .yaml file; empty = the scene's default (bare file: none)
  std::string out;            // directory
  bool previews = false;      // also depth_preview.png and labels_preview.png
};

struct RenderReport {
  std::string scene_path, camera, noise, gl;
  sim::WrittenFrame files;
  std::string ground_truth;   // objects.json
  int valid_depth_pixels = 0;
};

// Loads, applies the keyframe, renders, applies the sensor model seeded with
// `seed`, writes the frame. Throws seeksim::Error on any bad input.
RenderReport RenderToDirectory(const RenderRequest& request);

}  // namespace seeksim::scenarios
