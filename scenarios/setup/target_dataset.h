#pragma once
// Seeded synthetic data for seed 000's experiments (section VI, Table III):
// frames of the Baxter's left wrist camera (Xtion model) with the target's
// pose, size or shape and the viewpoint varied, and background frames
// without it, each turned into a scene graph and labelled with ground truth
// (for scoring and training labels only; the detector never sees it).
//
//   handle_drawer: baxter_drawer, the cabinet moved, turned and scaled;
//   pointing_hand: baxter_pointing, the forearm moved and turned above the
//                  table, the wrist and index-finger angles varied;
//   any other target with a target scene file (models/targets/, e.g. box,
//                  microwave): one of its instances moved and turned.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <ostream>
#include <string>
#include <vector>

#include "detector/graph/scene_graph.h"
#include "scenarios/experiments/target_scene_file.h"
#include "scenarios/setup/hand_rig.h"
#include "sim/renderer.h"
#include "sim/rgbd_frame.h"
#include "sim/sensor_noise.h"
#include "sim/world.h"

namespace seeksim::scenarios {

struct DrawerTruth {
  Eigen::Vector3d top_centre_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d front_normal_B = Eigen::Vector3d::Zero();  // outward
  std::vector<Eigen::Vector3d> handles_B;
};

// A target placed from its target scene file (a box, the microwave).
struct PlacedObjectTruth {
  std::string instance;   // the body placed in view
  Eigen::Vector3d origin_B = Eigen::Vector3d::Zero();
};

struct TargetTruth {
  bool present = false;
  DrawerTruth drawer;
  PointingTruth pointing;
  PlacedObjectTruth object;
  // Scene-graph surfaces that lie on the target (most of their pixels are its bodies).
  std::vector<int> target_nodes;
};

struct LabelledGraph {
  detector::graph::SceneGraph graph;
  TargetTruth truth;
  double segmentation_ms = 0;
};

struct TargetDatasetOptions {
  std::string target = "handle_drawer";   // one of TargetSceneNames()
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

// The target's scene with its arm and renderer: places the target (or takes it out of view) and the
// wrist camera as the dataset randomizes them, one draw at a time, so a caller can render one frame
// per seed (datasets, detection trials) or a sequence (Table III).
class TargetScene {
 public:
  explicit TargetScene(const std::string& target);  // one of TargetSceneNames()
  ~TargetScene();                                    // leaves the model as loaded
  TargetScene(const TargetScene&) = delete;
  TargetScene& operator=(const TargetScene&) = delete;
  // Resets the scene and places the target; returns the point the camera should look at.
  Eigen::Vector3d Place(bool present, std::mt19937_64& rng);
  // Draws an eye near the arm's home view of `look`, moves the arm there by IK and renders (before
  // any sensor model), the lights scaled by `light_scale`. nullopt (draw again) when the arm cannot
  // reach the view, or when more than 1% of the target's pixels lie nearer than `min_range` (the
  // sensor's: it would see no depth there, and whoever captured the frame would have stepped back).
  std::optional<sim::RgbdFrame> View(const Eigen::Vector3d& look, std::mt19937_64& rng, int width, int height,
                                     double light_scale = 1.0, double min_range = 0.0);
  // Place then View, both drawn again while the view is out of reach, at most `draws` times; nullopt
  // when no draw gave a view.
  std::optional<sim::RgbdFrame> PlaceAndView(bool present, std::mt19937_64& rng, int width, int height, double light_scale,
                                             double min_range, int draws);
  // As View, from a given eye (a planned next view, planner/next_view.h), at whatever roll about the
  // optical axis the arm reaches (a detector in the base frame needs no upright image).
  std::optional<sim::RgbdFrame> ViewFrom(const Eigen::Vector3d& eye, const Eigen::Vector3d& look, int width, int height,
                                         double light_scale = 1.0, double min_range = 0.0);
  // Ground truth of the last placement (scoring and labels only); with a graph, its target surfaces.
  TargetTruth Truth(const detector::graph::SceneGraph* graph, const sim::RgbdFrame& frame, int step) const;
  sim::World& world();
  sim::Renderer& renderer();
  const sim::World& world() const;

 private:
  std::optional<sim::RgbdFrame> Look(const Eigen::Vector3d& eye, const Eigen::Vector3d& look, bool free_roll, int width,
                                     int height, double light_scale, double min_range);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Renders, applies the sensor model and builds scene graphs. Progress to `log`.
std::vector<LabelledGraph> GenerateTargetFrames(const TargetDatasetOptions& options, std::ostream& log);

// The uniform scales the drawer cabinet is drawn at (models/catalogue.yaml has one object for each).
const std::vector<double>& DrawerCabinetScales();

}  // namespace seeksim::scenarios
