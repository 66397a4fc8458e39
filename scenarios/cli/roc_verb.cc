// `seeksim roc`: seed 001 Figure 10 measured by rerunning a green_box scenario's seeded trials at
// every MaxProbValue (trials/roc.h); CSV, PNG and a table.

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "scenarios/cli/verb.h"
#include "scenarios/experiments/build_info.h"
#include "scenarios/report/trial_plots.h"
#include "scenarios/trials/roc.h"

namespace seeksim::scenarios::cli {
namespace {

struct RocArgs {
  std::string scenario = "green_box_lookalikes", model, out = "out/roc", json;
  std::vector<double> thresholds = {0.5, 0.7, 0.8, 0.9, 0.95, 0.99, 0.999};
  int trials = 0;
  std::uint64_t seed = 0;
};

int Run(const CLI::App& c, const RocArgs& a) {
  GreenBoxTrialOptions o = LoadGreenBoxScenario(a.scenario);
  if (c.count("--trials")) o.trials = a.trials;
  if (c.count("--seed")) o.seed = a.seed;
  if (c.count("--model")) o.model_dir = a.model;
  std::filesystem::create_directories(a.out);
  const std::vector<RocPoint> roc = RerunRoc(o, a.thresholds, std::cerr);
  const std::string csv = a.out + "/roc.csv", png = a.out + "/roc.png";
  WriteRocCsv(roc, csv);
  PlotRoc(csv, png);
  std::string table = o.scenario + ": " + std::to_string(o.trials) + " trials rerun at each MaxProbValue, seed " +
                      std::to_string(o.seed) + "\n";
  char line[160];
  std::snprintf(line, sizeof line, "  %-14s %20s %20s %16s\n", "MaxProbValue", "false positive rate", "false negative rate",
                "snapshots, mean");
  table += line;
  nlohmann::json j = {{"scenario", o.scenario}, {"seed", o.seed}, {"trials", o.trials}, {"git_revision", kGitRevision},
                      {"points", nlohmann::json::array()}};
  for (const RocPoint& p : roc) {
    std::snprintf(line, sizeof line, "  %-14.6g %20.3f %20.3f %16.2f\n", p.threshold, p.false_positive_rate,
                  p.false_negative_rate, p.snapshots_mean);
    table += line;
    j["points"].push_back({{"max_prob_value", p.threshold}, {"false_positive_rate", p.false_positive_rate},
                           {"false_negative_rate", p.false_negative_rate}, {"snapshots_mean", p.snapshots_mean}});
  }
  PrintAndWrite(table + "ROC: " + csv + ", " + png + "\n", j, a.json, std::cout);
  return 0;
}

}  // namespace

Verb AddRocVerb(CLI::App& parent) {
  auto a = std::make_shared<RocArgs>();
  CLI::App* c = parent.add_subcommand("roc", "seed 001 Figure 10: the green-box search rerun at every MaxProbValue");
  c->add_option("--scenario", a->scenario, "a green_box scenario with and without the box (default green_box_lookalikes)");
  c->add_option("--max-prob", a->thresholds, "the MaxProbValues, comma-separated")->delimiter(',');
  c->add_option("--trials", a->trials)->check(WholeIn(2, 100000));
  c->add_option("--seed", a->seed);
  c->add_option("--model", a->model, "trained detector (default: the scenario's, or the cached one)");
  c->add_option("--out", a->out, "directory for roc.csv and roc.png");
  AddJsonOption(*c, a->json, "write the points as JSON");
  return {c, [c, a] { return Run(*c, *a); }};
}

}  // namespace seeksim::scenarios::cli
