// `seeksim run SCENARIO`: the closed-loop trials of a scenario of any kind
// (experiment_kinds.h). The scenario file gives every field; options given on
// the command line override it, and an option the scenario's kind has no use
// for is an error that names it. Exits 2 when any trial ended by an error (a
// sim::SimulationError: the simulation or the trial's world failed), 0 otherwise.

#include <algorithm>
#include <iostream>
#include <map>

#include "planner/region_search.h"
#include "scenarios/cli/experiment_kinds.h"
#include "scenarios/cli/verb.h"

namespace seeksim::scenarios::cli {
namespace {

// The options given on the command line, and only those, as overrides.
struct RunArgs {
  std::string scenario, json, noise, policy, model, out;
  // Every kind's settings by flag (ExperimentSettings): the text, read by the kind's table.
  std::map<std::string, std::string> settings;
};

ExperimentOverrides Overrides(const CLI::App& c, const RunArgs& a) {
  ExperimentOverrides v;
  auto given = [&](const char* flag) { return c.count(flag) > 0; };
  for (const KindSetting& s : ExperimentSettings()) {
    if (given(s.info.flag.c_str())) v.Set(s.info.flag, a.settings.at(s.info.flag));
  }
  if (given("--policy")) v.policy = a.policy;
  if (given("--model")) v.model_dir = a.model;
  if (given("--out")) v.out_dir = a.out;
  if (given("--noise")) v.noise = a.noise;
  return v;
}

int Run(const CLI::App& c, const RunArgs& a) {
  const std::unique_ptr<Experiment> experiment = MakeExperiment(a.scenario, Overrides(c, a));
  const Experiment::Report r = experiment->Run(std::cout);
  PrintAndWrite("\n" + r.table, r.json, a.json, std::cout);
  // A trial the simulation ended is no result: scripts and CI must not read the run as a pass.
  if (r.score.trial_errors > 0) {
    std::cerr << "seeksim: run: " << r.score.trial_errors << " of " << r.score.trials << " trials ended by an error\n";
    return 2;
  }
  return 0;
}

}  // namespace

Verb AddRunVerb(CLI::App& parent) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* c = parent.add_subcommand("run", "closed-loop trials of a scenario (green_box, detection, interaction)");
  c->add_option("scenario", a->scenario, "shipped scenario name (st12_green_box, drawer_detection, ...) or YAML file")
      ->required();
  // Every kind's settings, one flag each from their tables (checked there, as a scenario file's are).
  for (const KindSetting& s : ExperimentSettings()) {
    // The kinds that take it, each with its bounds where they differ.
    const bool one_bound = std::all_of(s.allowed.begin(), s.allowed.end(), [&](const std::string& b) { return b == s.allowed[0]; });
    std::string kinds;
    for (size_t k = 0; k < s.kinds.size(); ++k) {
      kinds += (k == 0 ? "" : one_bound ? ", " : "; ") + s.kinds[k] + (one_bound ? "" : ": " + s.allowed[k]);
    }
    c->add_option(s.info.flag, a->settings[s.info.flag], s.info.doc + " (" + kinds + (one_bound ? "; " + s.allowed[0] : "") + ")")
        ->type_name(s.info.kind == options::FieldKind::kGrid ? "ROWSxCOLS" : s.info.kind == options::FieldKind::kNumber ? "NUMBER"
                    : s.info.kind == options::FieldKind::kInteger ? "INT" : "TEXT");
  }
  c->add_option("--policy", a->policy, "search policy (green_box)")->check(CLI::IsMember(planner::SearchPolicyNames()));
  c->add_option("--model", a->model, "trained detector (seeksim train-cpt --out; green_box)");
  c->add_option("--out", a->out, "directory for per-trial JSON and the ROC (green_box)");
  AddNoiseOption(*c, a->noise, "sensor model of the robot camera");
  AddJsonOption(*c, a->json, "write the summary as JSON");
  return {c, [c, a] { return Run(*c, *a); }};
}

}  // namespace seeksim::scenarios::cli
