#pragma once
// The region samples a training counts, on any labelled frames (rendered by
// `seeksim train-cpt` or read from a stored dataset): the units one image
// scores, labelled by ground truth; the discretization cut-offs learned from
// the samples' quantiles; and the CPT counts under them (seed 001 section
// 5.5; steps 4 and 5 of green_box_training.h).

#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "detector/fusion/fusion_detector.h"
#include "sim/rgbd_frame.h"

namespace seeksim::scenarios {

struct ScoreSample {
  detector::fusion::SensorScores scores;
  bool present = false;
  bool lookalike = false;      // a look-alike's centre is in the unit (an absent unit may hold one too)
  double view_height = 0;      // m, the camera above the floor
  // What each sensor's reading of the unit's candidates took, s (all read): what the sensor order is
  // learned from (sensor_order.h).
  std::array<double, detector::fusion::kNumSensors> seconds{};
};

// The units one labelled image scores: its framed region (camera height x tan(fovy/2) - border) and
// its four sub-regions, each labelled by whether `truth` (NaN: absent) is in its catchment (the unit
// grown by ViewOptions::catch_margin, as the detector lets an object belong to it), and whether one of
// `lookalikes` (their centres) is. With `truth_shows` false (the box all but hidden), the units
// holding the box are left out; so are those holding one of `hidden_lookalikes` (look-alikes the
// bench hides as much).
std::vector<ScoreSample> ScoreUnits(const detector::fusion::FusionDetector& detector, const sim::SensorFrame& frame,
                                    const Eigen::Isometry3d& X_BC, const Eigen::Vector3d& truth, double border,
                                    const std::vector<Eigen::Vector2d>& lookalikes = {}, bool truth_shows = true,
                                    const std::vector<Eigen::Vector2d>& hidden_lookalikes = {});

// Step 5 on its own: every sensor's cut-offs learned from the samples' quantiles.
detector::fusion::FusionOptions LearnCutoffs(const std::vector<ScoreSample>& samples, detector::fusion::FusionOptions base);

// The CPT counts of `samples` discretized by `model`'s cut-offs.
detector::fusion::BayesNet CountSamples(const detector::fusion::FusionModel& model, const std::vector<ScoreSample>& samples,
                                        double laplace);

// Step 6 on its own: the order `model`'s sensors read in, learned by Algorithm 2 on the samples'
// levels (under `model`'s cut-offs and CPTs) and measured times, for the search's default
// MinProbValue, MaxProbValue and prior (sensor_order.h).
detector::fusion::SensorOrder LearnSampleSensorOrder(const detector::fusion::FusionModel& model,
                                                     const std::vector<ScoreSample>& samples);

// Step 4 on its own: the CPT counts of labelled images (camera poses in the base frame, box centres or
// NaN when absent), each scoring its framed region (camera height x tan(fovy/2) - border) and its four
// sub-regions with `model`'s sensors. Appends the scores to `samples` when given.
detector::fusion::BayesNet CountCpt(const detector::fusion::FusionModel& model, const std::vector<sim::RgbdFrame>& frames,
                                    const std::vector<Eigen::Isometry3d>& poses,
                                    const std::vector<Eigen::Vector3d>& truths, double border,
                                    std::vector<ScoreSample>* samples);

}  // namespace seeksim::scenarios
