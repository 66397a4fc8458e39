// `seeksim calibration`: a green_box run's region posteriors against the ground truth: the
// reliability table, ECE and Brier score (trials/calibration.h).

#include <filesystem>
#include <iostream>

#include "scenarios/cli/verb.h"
#include "scenarios/report/trial_plots.h"
#include "scenarios/trials/calibration.h"
#include "scenarios/trials/comparison.h"

namespace seeksim::scenarios::cli {

Verb AddCalibrationVerb(CLI::App& parent) {
  struct Args {
    std::string scenario, profile, json, out = "out/calibration";
    int trials = 0, bins = 10;
    std::uint64_t seed = 0;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("calibration", "whether a green_box search's region posteriors mean what they say");
  c->add_option("--scenario", a->scenario, "green_box scenario (name or YAML file)")->required();
  c->add_option("--profile", a->profile, "paper, seeksim or a profile file (seeksim compare); default: the scenario as it is");
  c->add_option("--trials", a->trials, "trials (default: the scenario's)")->check(WholeIn(1, 100000));
  c->add_option("--seed", a->seed, "seed of the trials (default: the scenario's); use one that no calibration was fitted on");
  c->add_option("--bins", a->bins, "posterior bins of the reliability table")->check(WholeIn(1, 100));
  c->add_option("--out", a->out, "directory for calibration.png");
  AddJsonOption(*c, a->json, "write the table, ece and brier as JSON");
  return {c, [a, c] {
            GreenBoxTrialOptions o = LoadGreenBoxScenario(a->scenario);
            if (!a->profile.empty()) o = WithProfile(o, a->profile);
            if (c->count("--trials")) o.trials = a->trials;
            if (c->count("--seed")) o.seed = a->seed;
            const CalibrationReport report =
                RunCalibration(o, a->profile.empty() ? detector::fusion::ProfileName(o.detector) : ProfileLabel(a->profile), a->bins, std::cout);
            std::cout << "\n" << FormatCalibration(report);
            std::filesystem::create_directories(a->out);
            const std::string png = a->out + "/calibration.png";
            PlotCalibration(report, png);
            std::cout << "plot: " << png << "\n";
            PrintAndWrite("", a->json.empty() ? nlohmann::json() : CalibrationJson(report), a->json, std::cout);
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli
