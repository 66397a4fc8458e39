#pragma once
// `seeksim detect --frame PATH` and `seeksim segment --frame PATH`: a captured frame (datasets/
// frame_file.h) through the same segmentation, scene graph and detectors as a simulated frame.
// The base frame is the file's camera pose (a seeksim frame or dataset, a BOP cam_R_w2c), an X_BC
// file given with --up, or, with --up auto (the default where the file has no pose), estimated from
// the floor or table plane (detector/graph/up_direction.h). Without a robot's base the templates'
// location constraints have no meaning: they are left out, and the report says which.
// Both write segments.png (each segment in its own colour over the image); detect also writes
// overlay.png (detect_command.h's drawing) and detections.json. With labels in the frame (a PCD
// label field) the segmentation is scored against them (trials/segmentation_scoring.h) and so are
// the detections.

#include <nlohmann/json.hpp>
#include <string>

#include "detector/graph/plane_segmentation.h"
#include "scenarios/datasets/frame_file.h"

namespace seeksim::scenarios {

struct FrameRequest {
  FrameFileOptions file;
  std::string up;              // "" = the file's pose, else auto; "auto"; or an X_BC file
  std::string target;          // detect: template name or YAML file
  std::string order_file;      // detect: learned order (JSON); empty = file order
  std::string out;             // empty = write no images
  detector::graph::SegmentationOptions segmentation = CapturedFrameSegmentation();
  detector::graph::ClusterOptions clusters;  // segment: the non-planar rest
};

struct FrameReport {
  std::string table;
  nlohmann::json json;
};

FrameReport RunSegmentFrame(const FrameRequest& request);
FrameReport RunDetectFrame(const FrameRequest& request);

// The segments at the frame's resolution, each in its own colour over the dimmed image (BGR).
cv::Mat DrawSegments(const cv::Mat& rgb, const cv::Mat& segments);

}  // namespace seeksim::scenarios
