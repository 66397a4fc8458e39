// `seeksim roc`: seed 001 Figure 10 measured by rerunning a green_box scenario's seeded trials at
// every MaxProbValue (trials/roc.h); CSV, PNG and a table.

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "scenarios/cli/verb.h"
#include "scenarios/experiments/build_info.h"
#include "scenarios/report/trial_plots.h"
#include "scenarios/trials/comparison.h"
#include "scenarios/trials/roc.h"

namespace seeksim::scenarios::cli {
namespace {

struct RocArgs {
  std::string scenario = "green_box_lookalikes", model, out = "out/roc", json;
  std::vector<std::string> profiles;
  std::vector<double> thresholds = {0.5, 0.7, 0.8, 0.9, 0.95, 0.99, 0.999};
  int trials = 0;
  std::uint64_t seed = 0;
};

// One profile's points as a table and as JSON: `curve` gets points, auc and distinct_points.
std::string RocTable(const std::vector<RocPoint>& roc, nlohmann::json& curve) {
  char line[160];
  std::snprintf(line, sizeof line, "  %-14s %20s %20s %16s\n", "MaxProbValue", "false positive rate", "false negative rate",
                "snapshots, mean");
  std::string table = line;
  nlohmann::json points = nlohmann::json::array();
  for (const RocPoint& p : roc) {
    std::snprintf(line, sizeof line, "  %-14.6g %20.3f %20.3f %16.2f\n", p.threshold, p.false_positive_rate,
                  p.false_negative_rate, p.snapshots_mean);
    table += line;
    points.push_back({{"max_prob_value", p.threshold}, {"false_positive_rate", p.false_positive_rate},
                      {"false_negative_rate", p.false_negative_rate}, {"snapshots_mean", p.snapshots_mean}});
  }
  const std::optional<double> auc = RocArea(roc);
  const int distinct = DistinctRocPoints(roc);
  curve["points"] = points;
  curve["auc"] = auc ? nlohmann::json(*auc) : nlohmann::json();
  curve["distinct_points"] = distinct;
  std::snprintf(line, sizeof line, "  %d distinct points; area under the ROC %s\n", distinct,
                auc ? std::to_string(*auc).c_str() : "undefined (fewer than 2 distinct points)");
  return table + line;
}

int Run(const CLI::App& c, const RocArgs& a) {
  GreenBoxTrialOptions o = LoadGreenBoxScenario(a.scenario);
  if (c.count("--trials")) o.trials = a.trials;
  if (c.count("--seed")) o.seed = a.seed;
  if (c.count("--model")) o.model_dir = a.model;
  // Every profile is read before the first trial runs.
  std::vector<GreenBoxTrialOptions> runs;
  for (const std::string& p : a.profiles) runs.push_back(WithProfile(o, p));
  std::filesystem::create_directories(a.out);
  std::string table = o.scenario + ": " + std::to_string(o.trials) + " trials rerun at each MaxProbValue, seed " +
                      std::to_string(o.seed) + "\n";
  nlohmann::json j = {{"scenario", o.scenario}, {"seed", o.seed}, {"trials", o.trials}, {"git_revision", kGitRevision}};
  if (a.profiles.empty()) {
    const std::vector<RocPoint> roc = RerunRoc(o, a.thresholds, std::cerr);
    const std::string csv = a.out + "/roc.csv", png = a.out + "/roc.png";
    WriteRocCsv(roc, csv);
    PlotRoc(csv, png);
    table += RocTable(roc, j);
    PrintAndWrite(table + "ROC: " + csv + ", " + png + "\n", j, a.json, std::cout);
    return 0;
  }
  // The same seeded trials under each profile (paired), the curves overlaid.
  std::vector<std::pair<std::string, std::string>> curves;
  j["profiles"] = nlohmann::json::array();
  for (size_t k = 0; k < runs.size(); ++k) {
    const std::string label = ProfileLabel(a.profiles[k]);
    std::cerr << "profile " << label << ":\n";
    const std::vector<RocPoint> roc = RerunRoc(runs[k], a.thresholds, std::cerr);
    const std::string csv = a.out + "/roc_" + label + ".csv";
    WriteRocCsv(roc, csv);
    curves.emplace_back(label, csv);
    nlohmann::json curve = {{"profile", label}};
    table += "profile " + label + ":\n" + RocTable(roc, curve);
    j["profiles"].push_back(curve);
  }
  const std::string png = a.out + "/roc.png";
  PlotRocCurves(curves, png);
  PrintAndWrite(table + "ROC: " + png + "\n", j, a.json, std::cout);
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
  c->add_option("--profiles", a->profiles,
                "comma-separated profiles (seeksim compare), each rerun on the same trials and overlaid: paper, seeksim, FILE")
      ->delimiter(',');
  c->add_option("--out", a->out, "directory for roc.csv and roc.png");
  AddJsonOption(*c, a->json, "write the points as JSON");
  return {c, [c, a] { return Run(*c, *a); }};
}

}  // namespace seeksim::scenarios::cli
