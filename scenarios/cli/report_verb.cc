// `seeksim report RUN_DIR`: an HTML page with plots of a run directory's outputs (report/report.h).

#include <iostream>

#include "scenarios/cli/verb.h"
#include "scenarios/report/report.h"

namespace seeksim::scenarios::cli {

Verb AddReportVerb(CLI::App& parent) {
  auto options = std::make_shared<ReportOptions>();
  CLI::App* c = parent.add_subcommand("report", "an HTML page with gnuplot plots of a run directory's outputs");
  c->add_option("run_dir", options->run_dir, "directory with trial_NNNN.json, tune.csv, table3.json, robustness.json")
      ->required();
  c->add_option("--paths", options->path_trials, "trials whose search path is drawn")->check(WholeIn(0, 1000));
  return {c, [options] {
            const ReportResult r = WriteReport(*options, std::cout);
            std::cout << "wrote " << r.html << " (" << r.sections.size() << " sections, " << r.images.size() << " images)\n";
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli
