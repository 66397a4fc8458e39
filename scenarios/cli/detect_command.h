#pragma once
// `seeksim detect`: one frame of a scene's robot camera through the seed 000
// graph detector. Prints every surface of the scene graph with the template
// nodes it can still play (U(s) after Algorithm 1) and, where it can play
// none, for each template node the first of its node constraints (file
// order) it fails, or "edges" where it passed them all; then the detections. Writes rgb.png, overlay.png (surfaces tinted, matched ones
// outlined, detections drawn) and detections.json.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>

#include "detector/graph/target_detector.h"
#include "sim/rgbd_frame.h"

namespace seeksim::scenarios {

struct DetectRequest {
  std::string scene = "baxter_pointing";
  std::string target;          // template name or YAML path; empty = the scene's graph target
  std::string order_file;      // learned order (JSON); empty = file order
  std::uint64_t seed = 1;      // sensor noise
  std::string noise;           // a preset (sim::NoisePresets) or a preset .yaml file; empty = the scene's
  int width = 640, height = 480;
  std::string out;             // empty = write nothing
};

struct DetectReport {
  detector::graph::GraphDetections detections;
  std::string table;           // the printed surfaces and detections
  nlohmann::json json;         // detections.json
};

DetectReport RunDetect(const DetectRequest& request);

// The frame with the graph's surfaces tinted, matched ones outlined and the
// detections drawn, at the frame's resolution (the graph was built on every
// `downsample`-th pixel).
cv::Mat DrawDetections(const sim::SensorFrame& frame, const detector::graph::SceneGraph& graph,
                       const detector::graph::GraphDetections& detections);

// The printed table: every surface of `graph` with the template nodes it can still play or its
// first failed check, then the detections.
std::string DetectTable(const std::string& target, const detector::graph::SceneGraph& graph,
                        const detector::graph::TargetTemplates& templates, const detector::graph::GraphDetections& d);

nlohmann::json DetectionsJson(const detector::graph::GraphDetections& d);

}  // namespace seeksim::scenarios
