#pragma once
// `seeksim train-cpt`: trains the green-box fusion detector in simulation as
// seed 001 section 6 did: images of the workspace from 6 arm positions under
// 3 luminosities, with the box present (random placements in view) and
// absent. Ground truth labels the training images only.
//   1. background GMM on the empty workspace;
//   2. five template views (box yaw 0..144 deg, camera 0.5 m above it) and
//      Algorithm 3's focal calibration from the first;
//   3. HSV bounds from the box's pixels;
//   4. CPT counts: each image scores its framed region and its 4 sub-regions
//      (the units the search scores), labelled by whether the box centre is inside.

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "detector/fusion/fusion_detector.h"

namespace seeksim::scenarios {

struct GreenBoxTrainingOptions {
  std::uint64_t seed = 1;
  int placements = 6;                              // box placements per view and luminosity (and as many absent)
  std::vector<double> luminosities = {0.6, 1.0, 1.4};
  int width = 640;
  int height = 480;
  detector::fusion::FusionOptions fusion;          // discretization thresholds
};

struct ScoreSample {
  detector::fusion::SensorScores scores;
  bool present = false;
};

struct GreenBoxTrainingResult {
  detector::fusion::FusionModel model;
  std::vector<ScoreSample> samples;
  int images = 0;
};

GreenBoxTrainingResult TrainGreenBox(const GreenBoxTrainingOptions& options, std::ostream& progress);

// Step 4 on its own: the CPT counts of labelled images (camera poses in the base frame, box centres or
// NaN when absent), each scoring its framed region (camera height x tan(fovy/2) - border) and its four
// sub-regions with `model`'s sensors. Appends the scores to `samples` when given.
detector::fusion::BayesNet CountCpt(const detector::fusion::FusionModel& model, const std::vector<sim::RgbdFrame>& frames,
                                    const std::vector<Eigen::Isometry3d>& poses,
                                    const std::vector<Eigen::Vector3d>& truths, double border,
                                    std::vector<ScoreSample>* samples);

// Score quantiles (10/50/90%) per sensor for present and absent samples: what
// the discretization thresholds cut.
std::string FormatScoreQuantiles(const std::vector<ScoreSample>& samples);

// Seed 001 Tables 1-3: counts per level for O = T and O = F, per sensor.
std::string FormatCptTables(const detector::fusion::BayesNet& cpt);

}  // namespace seeksim::scenarios
