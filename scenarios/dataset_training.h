#pragma once
// Training from a stored dataset (seeksim generate) instead of frames rendered
// on the fly, so that one dataset can train and another evaluate.
//   CPTs: the green-box sensors' counts over a green_box dataset's frames, each
//         scoring its framed region and four sub-regions, labelled by whether
//         the box's centre (scene_gt) lies inside. The colour bounds, background
//         model and templates come from a base model (seeksim train-cpt).

#include <ostream>
#include <string>

#include "scenarios/green_box_training.h"

namespace seeksim::scenarios {

GreenBoxTrainingResult TrainCptFromDataset(const std::string& dataset, const std::string& base_model, std::ostream& progress);

}  // namespace seeksim::scenarios
