#pragma once
// The ROC of the green-box search over MaxProbValue (seed 001 Figure 10:
// false positives against false negatives). From recorded trials: for each
// threshold t, a trial counts as "found" when some region it looked at had
// posterior >= t. False-positive rate over absent trials, false-negative
// rate over present ones. Written as CSV (report/trial_plots.h plots it).

#include <string>
#include <vector>

#include "scenarios/trials/green_box_trials.h"

namespace seeksim::scenarios {

struct RocPoint {
  double threshold = 0;
  double false_positive_rate = 0;
  double false_negative_rate = 0;
};

// Thresholds 0, 0.01, ..., 1. Throws if there are no present or no absent trials.
std::vector<RocPoint> ComputeRoc(const std::vector<GreenBoxTrial>& trials);
void WriteRocCsv(const std::vector<RocPoint>& roc, const std::string& path);

}  // namespace seeksim::scenarios
