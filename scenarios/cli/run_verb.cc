// `seeksim run SCENARIO`: the closed-loop trials of a scenario of any kind
// (experiment_kinds.h). The scenario file gives every field; options given on
// the command line override it, and an option the scenario's kind has no use
// for is an error that names it. Exits 2 when any trial ended by an error (a
// sim::SimulationError: the simulation or the trial's world failed), 0 otherwise.

#include <cmath>
#include <iostream>
#include <map>

#include "planner/region_search.h"
#include "scenarios/cli/experiment_kinds.h"
#include "scenarios/cli/verb.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios::cli {
namespace {

// The options given on the command line, and only those, as overrides.
struct RunArgs {
  std::string scenario, json, noise, policy, model, out, sensor;
  std::uint64_t seed = 0;
  int trials = 0, width = 0, height = 0;
  double absent_rate = 0, pose_error_mm = 0, pose_error_deg = 0;
  std::map<std::string, std::string> search;  // by schema name: the flag's text, read by the schema
};

ExperimentOverrides Overrides(const CLI::App& c, const RunArgs& a) {
  ExperimentOverrides v;
  auto given = [&](const char* flag) { return c.count(flag) > 0; };
  if (given("--trials")) v.trials = a.trials;
  if (given("--seed")) v.seed = a.seed;
  if (given("--absent-rate")) v.absent_rate = a.absent_rate;
  if (given("--policy")) v.policy = a.policy;
  if (given("--model")) v.model_dir = a.model;
  if (given("--out")) v.out_dir = a.out;
  if (given("--width")) v.width = a.width;
  if (given("--height")) v.height = a.height;
  if (given("--noise")) v.noise = a.noise;
  if (given("--pose-error-mm")) v.pose_error_mm = a.pose_error_mm;
  if (given("--pose-error-deg")) v.pose_error_deg = a.pose_error_deg;
  if (given("--sensor")) v.sensor = a.sensor;
  for (const auto& field : planner::SearchOptionsSchema().fields()) {
    if (given(field.info.flag.c_str())) v.search.emplace_back(field.info.name, a.search.at(field.info.name));
  }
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
  c->add_option("--trials", a->trials)->check(CLI::Range(1, 100000));
  c->add_option("--seed", a->seed);
  c->add_option("--absent-rate", a->absent_rate, "fraction of trials without the target")->check(CLI::Range(0.0, 1.0));
  c->add_option("--policy", a->policy, "search policy (green_box)")->check(CLI::IsMember(planner::SearchPolicyNames()));
  c->add_option("--model", a->model, "trained detector (seeksim train-cpt --out; green_box)");
  c->add_option("--out", a->out, "directory for per-trial JSON and the ROC (green_box)");
  c->add_option("--width", a->width)->check(CLI::Range(1, 100000));
  c->add_option("--height", a->height)->check(CLI::Range(1, 100000));
  AddJsonOption(*c, a->json, "write the summary as JSON");
  c->add_option("--pose-error-mm", a->pose_error_mm, "injected arm pose error, per-axis sigma (mm; green_box)")
      ->check(CLI::Range(0.0, 1000.0));
  c->add_option("--pose-error-deg", a->pose_error_deg, "injected arm pose error, per-axis sigma (deg; green_box)")
      ->check(CLI::Range(0.0, 90.0));
  AddNoiseOption(*c, a->noise, "sensor model of the robot camera");
  c->add_option("--sensor", a->sensor, "what reaches the detector (green_box): colour | rgbd");
  // The search's settings, one flag each from their schema (checked there, as a scenario file's are).
  for (const auto& field : planner::SearchOptionsSchema().fields()) {
    c->add_option(field.info.flag, a->search[field.info.name],
                  field.info.doc + " (green_box; " + options::ShowAllowed(field.info) + ")");
  }
  return {c, [c, a] { return Run(*c, *a); }};
}

}  // namespace seeksim::scenarios::cli
