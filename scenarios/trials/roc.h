#pragma once
// The ROC of the green-box search over MaxProbValue (seed 001 Figure 10:
// false positives against false negatives), measured the paper's way: the
// same seeded trials are run again at every MaxProbValue, so each point is
// what the search does with that threshold (where it stops, what it
// refines), not a re-reading of one run's posteriors.
// False-positive rate: absent trials that ended FOUND; false-negative rate:
// present trials not found within the success distance. Written as CSV
// (report/trial_plots.h plots it).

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

}  // namespace seeksim::scenarios
