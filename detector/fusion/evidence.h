#pragma once
// What a look at a region comes to, in the terms the search reads: the sensors
// (Sensor, SensorScores), their evidence about presence before any prior
// (Evidence, Eq. 5 without p(O)), what the search will decide from it
// (Settle), and where the box is (BoxEstimate). The planner's interface
// (planner/region_analyzer.h) includes this header alone, so any detector, a
// test double or a Python callable can drive the search without the fusion
// detector behind it.

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <vector>

#include "detector/fusion/box_pose_fit.h"

namespace seeksim::detector::fusion {

enum class Sensor { kColour = 0, kShape = 1, kTexture = 2 };
inline constexpr int kNumSensors = 3;
inline constexpr std::array<const char*, kNumSensors> kSensorNames = {"colour", "shape", "texture"};

// What one observation says about presence before any prior: p(observation | O)
// for O = present and absent. Default: no information.
struct Evidence {
  double given_present = 1, given_absent = 1;
  // Equation 5 with prior p(O = present); the prior itself when both likelihoods are 0.
  double Posterior(double prior) const;
  // Independent observations' evidence together (the naive Bayes product, as over several views).
  Evidence& operator*=(const Evidence& other) {
    given_present *= other.given_present;
    given_absent *= other.given_absent;
    return *this;
  }
};

// What a look decides: with the region's prior, a posterior below `below` (and below `at_or_above`)
// or at or above `at_or_above` settles it. The default never settles (every sensor is read).
struct Settle {
  double prior = 0.5;
  double below = 0;
  double at_or_above = 2;
  bool never() const { return below <= 0 && at_or_above > 1; }
  void Validate() const;
};

struct SensorScores {
  double colour = 0, shape = 0, texture = 0;
  // Whether the shape sensor read the candidate: false where the look was settled without it
  // (shape is then 0 and the network leaves the sensor out).
  bool shape_read = true;
  // Whether the texture sensor read the print: false where too little of the candidate's face shows
  // to judge it (texture is then 0 and the network leaves the sensor out).
  bool texture_read = true;
  // How much of the candidate's fitted silhouette its blob fills (1 without a candidate): below the
  // network's partial-view cut the view is judged by the partial-view tables (bayes_net.h).
  double visible = 1;
  // One sensor's score, in kSensorNames' order; none where the sensor read nothing.
  std::optional<double> reading(int sensor) const {
    if (sensor == static_cast<int>(Sensor::kTexture)) return texture_read ? std::optional<double>(texture) : std::nullopt;
    if (sensor == static_cast<int>(Sensor::kShape)) return shape_read ? std::optional<double>(shape) : std::nullopt;
    return colour;
  }
};

inline std::array<Eigen::Vector3d, 8> ZeroCorners() {
  std::array<Eigen::Vector3d, 8> corners;
  corners.fill(Eigen::Vector3d::Zero());
  return corners;
}

// The box located in the base frame B (m, rad).
struct BoxEstimate {
  Eigen::Vector3d centre_B = Eigen::Vector3d::Zero();
  double yaw = 0;                          // rad, of the long side about z
  std::array<Eigen::Vector3d, 8> corners_B = ZeroCorners();
  double triangle_distance = 0;            // m, Algorithm 3 (length * F / pixels)
  bool from_depth = false;
  int pixels = 0;
  double fit_rms_px = 0;                   // the silhouette fit's residual
  std::vector<BoxObservation> views;       // what the estimate was fitted to (refinement adds to them)
};

}  // namespace seeksim::detector::fusion
