#pragma once
// The ROC of the green-box search over MaxProbValue (seed 001 Figure 10:
// false positives against false negatives), measured the paper's way: the
// same seeded trials are run again at every MaxProbValue, so each point is
// what the search does with that threshold (where it stops, what it
// refines), not a re-reading of one run's posteriors.
// False-positive rate: absent trials that ended FOUND; false-negative rate:
// present trials not found within the success distance. Written as CSV
// (report/trial_plots.h plots it).

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "scenarios/experiments/green_box_scenario.h"

namespace seeksim::scenarios {

struct RocPoint {
  double threshold = 0;
  double false_positive_rate = 0;
  double false_negative_rate = 0;
  double snapshots_mean = 0;
};

// One rerun of `options`' trials per threshold (each in (min_prob, 1]; MinProbValue is lowered to half
// a threshold below it). Throws if the trials have no present or no absent one, or a threshold is bad.
std::vector<RocPoint> RerunRoc(const GreenBoxTrialOptions& options, const std::vector<double>& thresholds,
                               std::ostream& progress);
void WriteRocCsv(const std::vector<RocPoint>& roc, const std::string& path);
// The area under the ROC as true positives (1 - false negatives) against false positives, the
// trapezoids through the points sorted by false positives, from (0, 0) to (1, 1); none where the
// points are fewer than two distinct (false positive, false negative) pairs, which draw no curve.
std::optional<double> RocArea(const std::vector<RocPoint>& roc);
// The distinct (false positive, false negative) pairs among the points.
int DistinctRocPoints(const std::vector<RocPoint>& roc);

}  // namespace seeksim::scenarios
