#pragma once
// Plots of trial results with gnuplot (report/gnuplot.h): the ROC over
// MaxProbValue and the robustness curves. Each throws with gnuplot's status if
// it fails or is missing.

#include <string>

#include "scenarios/trials/robustness.h"

namespace seeksim::scenarios {

// The ROC CSV of WriteRocCsv as false negatives against false positives.
void PlotRoc(const std::string& csv, const std::string& png);
// Success rate against level, one panel per fault.
void PlotRobustness(const RobustnessReport& report, const std::string& png);

}  // namespace seeksim::scenarios
