#pragma once
// What the green-box detector learns in training (green_box_training.h) and
// how it is kept: its profile (detector_profile.h), the colour bounds, the
// background GMM (the profile's), the template faces,
// Algorithm 3's focal length, the CPTs, the discretization cut-offs and the
// sensor order, in DIR/model.json beside the template PNGs.

#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "detector/fusion/background_model.h"
#include "detector/fusion/bayes_net.h"
#include "detector/fusion/box_pose_fit.h"
#include "detector/fusion/colour_sensor.h"
#include "detector/fusion/detector_profile.h"
#include "detector/fusion/levels.h"
#include "detector/fusion/paper_background.h"
#include "detector/fusion/sensor_order.h"

namespace seeksim::detector::fusion {

struct FusionOptions {
  // Defaults from the score quantiles `seeksim train-cpt` prints (seed 1).
  LevelThresholds colour{0.15, 0.4, 0.7};
  LevelThresholds shape{0.1, 0.2, 0.35};
  LevelThresholds texture{0.65, 0.75, 0.85};
  // A view is partial (the network's partial-view tables) where the blob fills less than this of its
  // fitted silhouette. A box in full view fills 0.9-1 of it, a tin or a bottle pack 0.5-0.85
  // (samples.csv of a default training, seed 1).
  double partial_below = 0.85;
  double floor_z = 0.0;                 // m, workspace plane in the base frame (a fact of the set-up)
  double min_blob_fraction = 0.15;      // smallest box blob, fraction of the expected area
  double floor_sigma_m = BoxFitOptions{}.floor_sigma_m;  // the fit's floor prior (0: none)
  void Validate() const;
};

// Everything the detector learns in training, saved as one JSON document
// plus template PNGs in a directory.
struct FusionModel {
  DetectorProfile profile = DetectorProfile::kSeeksim;  // whose sensors (model.json's "detector")
  HsvBounds colour;                     // seeksim's percentile box, or the paper's SVM-learned bounds
  BackgroundModel background;           // seeksim's profile
  std::optional<PaperBackground> paper_background;  // the paper's: equation 4's GMM over RGB
  std::vector<cv::Mat> templates_rgb;   // five rectified top faces, RGB, the canonical face size
  double template_distance = 0.5;       // m
  double focal_px = 0;                  // Algorithm 3's calibrated focal length
  BayesNet cpt;
  BoxDimensions box;
  FusionOptions options;
  SensorOrder sensor_order;             // learned in training (file order in a model saved without one)
  std::uint64_t seed = 0;               // training seed, recorded

  // Writes DIR/model.json and DIR/template_K.png atomically.
  void Save(const std::string& directory) const;
  // Throws naming the file and field on anything missing or malformed.
  static FusionModel Load(const std::string& directory);
  // model.json's text as Load reads it (`path` names it in errors); the template images are read from
  // `directory`. Every field is checked: kind, range, finiteness, unknown and repeated keys.
  static FusionModel Parse(const std::string& text, const std::string& directory, const std::string& path);
};

}  // namespace seeksim::detector::fusion
