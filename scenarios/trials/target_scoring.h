#pragma once
// Scoring seed 000 detections against ground truth (scoring only: the
// detector never sees the truth). A drawer or pointing detection is true
// within 5 cm of the truth (drawer top centre, fingertip); any other target's
// object is true when at least half of its surfaces lie on the placed
// instance (TargetTruth::target_nodes, which the caller must fill). At most
// one true detection per frame; the others are false positives.

#include <vector>

#include "detector/graph/target_detector.h"
#include "scenarios/setup/target_dataset.h"

namespace seeksim::scenarios {

constexpr double kHitDistance = 0.05;  // m

struct TargetScore {
  int tp = 0, fp = 0, fn = 0;
  // Per true detection: top centre / fingertip error (mm), front normal / pointing direction error (deg),
  // handle error (mm, drawers with a handle found).
  std::vector<double> position_mm, angle_deg, handle_mm;
  double precision() const { return tp + fp > 0 ? static_cast<double>(tp) / (tp + fp) : 0; }
  double recall() const { return tp + fn > 0 ? static_cast<double>(tp) / (tp + fn) : 0; }
};

// Adds one frame's detections to `score`.
void ScoreFrame(const detector::graph::GraphDetections& detections, const TargetTruth& truth, TargetScore& score);

}  // namespace seeksim::scenarios
