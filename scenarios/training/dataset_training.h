#pragma once
// Training from a stored dataset (seeksim generate) instead of frames rendered
// on the fly, so that one dataset can train and another evaluate.
//   CPTs: the green-box sensors' counts over a green_box dataset's frames, each
//         scoring its framed region and four sub-regions, labelled by whether
//         the box's centre (scene_gt) lies inside. The colour bounds, background
//         model and templates come from a base model (seeksim train-cpt).
//   Orders: a constraint-checking order (seed 000 Algorithm 2 or another
//         policy) learned on the scene graphs of a dataset's frames, and its
//         cost replayed on a second dataset against the template's file order.

#include <ostream>
#include <string>
#include <vector>

#include "scenarios/training/green_box_training.h"

namespace seeksim::scenarios {

// A green_box dataset's frames as CountCpt takes them: images, camera poses, box centres (NaN when
// the box is not in view).
struct GreenBoxLabelledFrames {
  std::vector<sim::RgbdFrame> frames;
  std::vector<Eigen::Isometry3d> poses;
  std::vector<Eigen::Vector3d> truths;
  int with_box = 0;
};
GreenBoxLabelledFrames LoadGreenBoxFrames(const std::string& dataset);

GreenBoxTrainingResult TrainCptFromDataset(const std::string& dataset, const std::string& base_model, std::ostream& progress);

struct OrderFromDataset {
  std::string target, policy;
  std::vector<std::string> order;     // constraint names
  int train_frames = 0, test_frames = 0;
  double train_ms_per_frame = 0;      // modelled cost of the order on the training frames
  double test_ms_per_frame = 0, test_file_order_ms_per_frame = 0;  // on the test frames (0 without one)
};

// Learns an order for `target` (handle_drawer | pointing_hand, or a template file) on `train`'s frames
// and writes it to `out` with its provenance; replays it on `test` when given.
OrderFromDataset LearnOrderFromDataset(const std::string& train, const std::string& test, const std::string& target,
                                       const std::string& policy, const std::string& out, std::ostream& progress);

}  // namespace seeksim::scenarios
