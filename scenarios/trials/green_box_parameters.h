#pragma once
// The parameters a tuning grid may set on a green-box experiment: the search's,
// by the tune names of planner::SearchOptionsSchema() (seed 001's names or ours:
// MAXDEPTH | max_depth, MaxProbValue | max_prob, ...); and the detector's discretization cut-offs SENSOR_LEVEL (colour|shape|texture _
// unlikely|likely|found) and the colour test's HSV bounds hsv_lower_h ...
// hsv_upper_v (OpenCV units: H 0-180, S and V 0-255), which change the
// detector's model and so its CPTs.

#include <string>

#include "detector/fusion/fusion_detector.h"
#include "scenarios/experiments/green_box_scenario.h"

namespace seeksim::scenarios {

// Seed 001's or our name to ours; throws naming the parameter and the tunable ones.
std::string CanonicalGreenBoxParameter(const std::string& name);
// A cut-off or an HSV bound: the detector's model, not the search.
bool IsDetectorParameter(const std::string& name);
// Sets a search parameter on `options`; detector parameters are left alone. Throws naming the
// parameter when the value is outside the schema's bounds (a fraction for an integer).
void ApplySearchParameter(GreenBoxTrialOptions& options, const std::string& name, double value);
// Sets a detector parameter on `model`.
void ApplyDetectorParameter(detector::fusion::FusionModel& model, const std::string& name, double value);
// Throws unless the model's cut-offs are ordered and its HSV bounds are ranges.
void ValidateDetectorParameters(const detector::fusion::FusionModel& model);

}  // namespace seeksim::scenarios
