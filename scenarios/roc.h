#pragma once
// The ROC of the green-box search over MaxProbValue (seed 001 Figure 10:
// false positives against false negatives). From recorded trials: for each
// threshold t, a trial counts as "found" when some region it looked at had
// posterior >= t. False-positive rate over absent trials, false-negative
// rate over present ones. Written as CSV and plotted to PNG with gnuplot.

#include <string>
#include <vector>

#include "scenarios/green_box_trials.h"

namespace seeksim::scenarios {

struct RocPoint {
  double threshold = 0;
  double false_positive_rate = 0;
  double false_negative_rate = 0;
};

// Thresholds 0, 0.01, ..., 1. Throws if there are no present or no absent trials.
std::vector<RocPoint> ComputeRoc(const std::vector<GreenBoxTrial>& trials);
void WriteRocCsv(const std::vector<RocPoint>& roc, const std::string& path);
// Runs gnuplot on the CSV; throws with gnuplot's status if it fails or is missing.
void PlotRoc(const std::string& csv, const std::string& png);

}  // namespace seeksim::scenarios
