#pragma once
// What a green-box training prints and writes beside the model: seed 001's
// Tables 1-3 next to the paper's rows, the score quantiles the cut-offs cut,
// and every balanced sample as CSV.

#include <string>
#include <vector>

#include "detector/fusion/bayes_net.h"
#include "scenarios/training/green_box_training.h"

namespace seeksim::scenarios {

// Seed 001 Tables 1-3: counts per level for O = T and O = F, per sensor, each row also normalized,
// beside the paper's normalized rows (the full-view tables), then the partial-view tables' counts.
std::string FormatCptTables(const detector::fusion::BayesNet& cpt);

// Score quantiles (10/50/90%) per sensor for present and absent samples: what
// the discretization thresholds cut.
std::string FormatScoreQuantiles(const std::vector<ScoreSample>& samples);
// The learned sensor order and what it saved on its samples, a line.
std::string FormatSensorOrder(const detector::fusion::SensorOrder& order);

// The samples as CSV (colour, shape, texture, visible, present, lookalike, view_height_m), one a line: what the
// cut-offs and CPTs were learned from, for a user to study or learn them otherwise.
std::string SamplesCsv(const std::vector<ScoreSample>& samples);

}  // namespace seeksim::scenarios
