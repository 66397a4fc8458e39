#pragma once
// Seeded synthetic data for seed 000's handle-drawer experiment: frames of
// the Baxter's left wrist camera (Xtion model) with the drawer cabinet's
// pose, size and the viewpoint varied, and background frames without it,
// each turned into a scene graph and labelled with ground truth (for scoring
// and training labels only).

#include <Eigen/Geometry>
#include <cstdint>
#include <ostream>
#include <vector>

#include "detector/graph/scene_graph.h"

namespace seeksim::scenarios {

struct DrawerTruth {
  bool present = false;
  Eigen::Vector3d top_centre_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d front_normal_B = Eigen::Vector3d::Zero();  // outward
  std::vector<Eigen::Vector3d> handles_B;
};

struct LabelledGraph {
  detector::graph::SceneGraph graph;
  DrawerTruth truth;
  double segmentation_ms = 0;
};

struct DrawerDatasetOptions {
  std::uint64_t seed = 1;
  int targets = 50;        // frames with the drawer
  int backgrounds = 50;    // frames without it
  int width = 640;
  int height = 480;
};

// Renders, adds Xtion noise and builds scene graphs. Progress to `log`.
std::vector<LabelledGraph> GenerateDrawerFrames(const DrawerDatasetOptions& options, std::ostream& log);

}  // namespace seeksim::scenarios
