#pragma once
// What a green-box training prints and writes beside the model: seed 001's
// Tables 1-3 next to the paper's rows, the score quantiles the cut-offs cut,
// and every balanced sample as CSV.

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "detector/fusion/bayes_net.h"
#include "scenarios/training/green_box_training.h"

namespace seeksim::scenarios {

// One of seed 001's Tables 1-3 (a sensor's full-view CPT) beside the paper's: rows [0] = T (the box
// there), [1] = F; columns the levels Rejected, Unlikely, Likely, Found.
struct CptBesidePaper {
  using Rows = std::array<std::array<double, 4>, 2>;
  Rows counts, normalized;  // ours: the counts and each row over its total (0 where a row is empty)
  Rows paper;               // the paper's row, normalized
  Rows difference;          // normalized - paper
};
// Colour, shape, texture (Tables 1, 2, 3).
std::array<CptBesidePaper, 3> CompareWithPaper(const detector::fusion::BayesNet& cpt);
// The same as JSON: "cpt_colour", "cpt_shape", "cpt_texture", each with rows "T" and "F" (ours,
// normalized), "paper" and "difference" (each rows "T" and "F") and "counts"; four numbers a row.
nlohmann::json CptBesidePaperJson(const detector::fusion::BayesNet& cpt);

// Seed 001 Tables 1-3: counts per level for O = T and O = F, per sensor, each row also normalized,
// beside the paper's normalized rows and the difference (the full-view tables), then the partial-view
// tables' counts.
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
