#pragma once
// `seeksim train-cpt`: trains the green-box fusion detector (either profile,
// detector_profile.h) in simulation as seed 001 section 6 did: images of the workspace from 6 arm positions under
// 3 luminosities, with the box present (random placements in view) or
// absent, and look-alikes (models/objects/lookalikes.xml) in view of some.
// Every image gets the camera's colour noise. Ground truth labels the
// training images only.
//   1. background GMM on the empty workspace (seeksim's over the HSV cone, or
//      the paper's over RGB with equation 4's threshold);
//   2. five template views (camera 0.5 m above the box), their top faces
//      rectified, and Algorithm 3's focal calibration from the first;
//   3. HSV bounds from the box's pixels in the templates and one image per
//      view and luminosity (seeksim's percentiles, or the paper's SVM);
//   4. region samples: each image scores its framed region and its 4
//      sub-regions (the units the search scores), labelled by whether the box
//      centre is inside; a unit holding only a look-alike is a negative.
//      Images are taken until each class has `samples_per_class`, then both
//      classes are cut to that many (seeded): the CPTs are balanced. The
//      absent class holds `lookalike_share` units with a look-alike, the rest
//      empty or clutter: enough look-alikes for the absent row to describe
//      them (with a third, a box printed otherwise still passed for the box
//      in 2 of 40 trials), while empty regions stay rejected because the
//      present row has almost nothing where they score;
//   5. the discretization cut-offs, learned from those samples' quantiles
//      (LearnLevelThresholds), and the CPT counts under them;
//   6. the order the sensors read in, learned by Algorithm 2 on the samples'
//      levels and measured times for the search's default MinProbValue,
//      MaxProbValue and prior (sensor_order.h).
// Steps 4 and 5 on their own, on any labelled frames: region_samples.h.

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "detector/fusion/fusion_detector.h"
#include "scenarios/training/region_samples.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios {

struct GreenBoxTrainingOptions {
  // Whose sensors are trained (detector_profile.h). The paper's learns its colour bounds with an SVM
  // and its background as equation 4's GMM over RGB; ForProfile gives it the paper's training.
  detector::fusion::DetectorProfile profile = detector::fusion::DetectorProfile::kSeeksim;
  std::uint64_t seed = 1;
  int samples_per_class = 3000;                    // region samples of each class the CPTs count
  std::vector<double> luminosities = {0.6, 1.0, 1.4};
  int width = 640;
  int height = 480;
  double laplace = 1.0;                            // CPT smoothing; 0: the paper's plain counts
  double lookalike_rate = 0.7;                     // fraction of images with 1-3 look-alikes in view
  double lookalike_share = 0.6;                    // fraction of the absent samples that hold a look-alike
  // Fraction of images with the bench in view, over part of the box where the box is in view, else
  // over part of a look-alike where one is: they teach the partial-view CPTs (bayes_net.h) what a
  // partly hidden box scores, and a partly hidden look-alike. 0: no partial view of the box is
  // counted, so the partial-view tables hold look-alikes only and a partly hidden box is judged by
  // the full-view tables.
  double occluder_rate = 0.3;
  // A unit holding the box counts as present only where this much of the box's silhouette shows;
  // one hiding more is left out of both classes (counted as present, a box all but hidden taught the
  // CPTs that the box may show no print). So is a unit holding a look-alike the bench hides as much
  // (counted as absent, it taught them that a box showing a third and no print is none).
  double min_visible_fraction = 0.5;
  double present_rate = 0.8;                       // fraction of images with the box in view
  sim::SensorNoiseOptions noise = sim::SensorNoiseOptions::StMc33();  // on every training image
  // The floors the workspace may have (FloorKinds()): the background is learned on each, and each
  // labelled image lays one at random. Empty: the scene's own.
  std::vector<std::string> floors;
  detector::fusion::FusionOptions fusion;          // all but the cut-offs, which training learns
  void Validate() const;
  // The defaults of a profile. The paper's trains as section 6 did: 6 arm positions, 3 luminosities,
  // no look-alikes and no occluder in view, plain counts (laplace 0) and no partial-view tables
  // (partial_below 0: the paper's network has no such variable).
  static GreenBoxTrainingOptions ForProfile(detector::fusion::DetectorProfile profile);
};


struct GreenBoxTrainingResult {
  detector::fusion::FusionModel model;
  std::vector<ScoreSample> samples;                // the balanced samples the CPTs count
  int images = 0;
  int present_seen = 0, absent_seen = 0;           // region samples before balancing
  int lookalike_seen = 0;                          // absent ones holding a look-alike, before balancing
};

GreenBoxTrainingResult TrainGreenBox(const GreenBoxTrainingOptions& options, std::ostream& progress);

}  // namespace seeksim::scenarios
