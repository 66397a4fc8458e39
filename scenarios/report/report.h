#pragma once
// `seeksim report RUN_DIR`: one self-contained HTML page (RUN_DIR/report.html,
// its images in RUN_DIR/report/) of whatever measured outputs RUN_DIR holds:
//   trial_NNNN.json (seeksim run --out)  summary, snapshot-count histogram, error CDF,
//                                         the ROC over MaxProbValue (with present and absent trials),
//                                         and for the first trials the search path drawn over a
//                                         rendered top view of the workspace, regions numbered in order
//   tune.csv (seeksim tune --out)         the Pareto front of snapshots against error, success as colour
//   table3.json (seeksim table3 --json)   Table III: the orders' checking times per target
//   robustness.json (+ robustness.png)    success per fault level
// Plots are gnuplot PNGs; the page links only images it wrote (or found beside the JSON).

#include <ostream>
#include <string>
#include <vector>

namespace seeksim::scenarios {

struct ReportOptions {
  std::string run_dir;
  int path_trials = 3;   // trials whose search path is drawn
};

struct ReportResult {
  std::string html;                 // path of the page
  std::vector<std::string> images;  // paths of the images it shows
  std::vector<std::string> sections;
};

// Throws when RUN_DIR holds none of the outputs above, naming what it looked for.
ReportResult WriteReport(const ReportOptions& options, std::ostream& progress);

}  // namespace seeksim::scenarios
