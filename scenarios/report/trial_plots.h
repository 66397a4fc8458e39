#pragma once
// Plots of trial results with gnuplot (report/gnuplot.h): the ROC over
// MaxProbValue, the robustness curves and the profiles compared. Each throws with gnuplot's status if
// it fails or is missing.

#include <string>
#include <utility>
#include <vector>

#include "scenarios/trials/calibration.h"
#include "scenarios/trials/comparison.h"
#include "scenarios/trials/robustness.h"

namespace seeksim::scenarios {

// The ROC CSV of WriteRocCsv as false negatives against false positives.
void PlotRoc(const std::string& csv, const std::string& png);
// Several profiles' ROC CSVs overlaid, each titled by its label.
void PlotRocCurves(const std::vector<std::pair<std::string, std::string>>& labelled_csvs, const std::string& png);
// Success rate against level, one panel per fault.
void PlotRobustness(const RobustnessReport& report, const std::string& png);
// Per scenario, one bar a profile: success rate, and the median snapshots with the box present.
void PlotComparison(const ComparisonReport& report, const std::string& png);
// The reliability diagram: each bin's share of looks at the box against its mean posterior, beside
// the diagonal of a calibrated search, and the looks per bin.
void PlotCalibration(const CalibrationReport& report, const std::string& png);

}  // namespace seeksim::scenarios
