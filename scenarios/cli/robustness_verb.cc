// `seeksim robustness`: success, snapshots and error per level of injected faults (trials/robustness.h).

#include <filesystem>
#include <iostream>

#include "scenarios/cli/experiment_kinds.h"
#include "scenarios/cli/verb.h"
#include "scenarios/report/trial_plots.h"
#include "scenarios/trials/robustness.h"

namespace seeksim::scenarios::cli {

Verb AddRobustnessVerb(CLI::App& parent) {
  struct Args {
    std::string scenario, model, json, out = "out/robustness";
    std::vector<std::string> faults;
    int trials = 0;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("robustness", "success, snapshots and error per level of injected faults");
  c->add_option("--scenario", a->scenario, "green_box or detection scenario (name or YAML file)")->required();
  c->add_option("--fault", a->faults, "NAME=LEVELS, mild to severe (a,b,c | lo:hi[:step]); repeatable")->required();
  c->add_option("--trials", a->trials, "trials per level (default: the scenario's)")->check(WholeIn(1, 100000));
  c->add_option("--model", a->model, "trained green-box detector (default: the scenario's)");
  c->add_option("--out", a->out, "directory for robustness.png");
  AddJsonOption(*c, a->json, "write the levels as JSON");
  return {c, [c, a] {
            std::vector<SweptParameter> faults;
            for (const std::string& f : a->faults) faults.push_back(ParseSweptParameter(f, "--fault"));
            ExperimentOverrides overrides;
            if (c->count("--trials")) overrides.Set("--trials", std::to_string(a->trials));
            if (c->count("--model")) overrides.model_dir = a->model;
            const std::unique_ptr<Experiment> experiment = MakeExperiment(a->scenario, overrides);
            const RobustnessReport report = RunRobustness(*experiment, faults, std::cout);
            std::cout << "\n" << FormatRobustness(report);
            std::filesystem::create_directories(a->out);
            const std::string png = a->out + "/robustness.png";
            PlotRobustness(report, png);
            std::cout << "plot: " << png << "\n";
            PrintAndWrite("", a->json.empty() ? nlohmann::json() : RobustnessJson(report), a->json, std::cout);
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli
