#pragma once
// Seeded synthetic data for seed 000's experiments (section VI, Table III):
// frames of the Baxter's left wrist camera (Xtion model) with the target's
// pose, size or shape and the viewpoint varied, and background frames
// without it, each turned into a scene graph and labelled with ground truth
// (for scoring and training labels only; the detector never sees it).
//
//   handle_drawer: baxter_drawer, the cabinet moved, turned and scaled;
//   pointing_hand: baxter_pointing, the forearm moved and turned above the
//                  table, the wrist and index-finger angles varied.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "detector/graph/scene_graph.h"
#include "scenarios/hand_rig.h"
#include "sim/rgbd_frame.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios {

struct DrawerTruth {
  Eigen::Vector3d top_centre_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d front_normal_B = Eigen::Vector3d::Zero();  // outward
  std::vector<Eigen::Vector3d> handles_B;
};

struct TargetTruth {
  bool present = false;
  DrawerTruth drawer;
  PointingTruth pointing;
  // Scene-graph surfaces that lie on the target (most of their pixels are its bodies).
  std::vector<int> target_nodes;
};

struct LabelledGraph {
  detector::graph::SceneGraph graph;
  TargetTruth truth;
  double segmentation_ms = 0;
};

struct TargetDatasetOptions {
  std::string target = "handle_drawer";   // handle_drawer | pointing_hand
  std::uint64_t seed = 1;
  int targets = 50;        // frames with the target
  int backgrounds = 50;    // frames without it
  int width = 640;
  int height = 480;
  detector::graph::SegmentationOptions segmentation;
  sim::SensorNoiseOptions noise = sim::SensorNoiseOptions::Xtion();
  // Called with every frame (after the sensor model) and its labelled graph, e.g. to write images.
  std::function<void(int index, const sim::RgbdFrame& frame, const LabelledGraph& item)> on_frame;
};

// Renders, applies the sensor model and builds scene graphs. Progress to `log`.
std::vector<LabelledGraph> GenerateTargetFrames(const TargetDatasetOptions& options, std::ostream& log);

}  // namespace seeksim::scenarios
