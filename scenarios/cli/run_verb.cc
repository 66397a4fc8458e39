// `seeksim run SCENARIO`: closed-loop trials of a green_box or detection
// scenario. The scenario file gives every field; options given on the command
// line override it, and an option the scenario's kind has no use for is an error.

#include <cmath>
#include <iostream>

#include "scenarios/cli/verb.h"
#include "scenarios/experiments/detection_scenario.h"
#include "scenarios/experiments/green_box_scenario.h"
#include "scenarios/experiments/scenario_file.h"
#include "scenarios/report/trial_plots.h"
#include "scenarios/trials/detection_trials.h"
#include "scenarios/trials/green_box_trials.h"
#include "scenarios/trials/roc.h"
#include "sim/check.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios::cli {
namespace {

struct RunArgs {
  std::string scenario, json, noise = "none";
  GreenBoxTrialOptions trials;
  double pose_error_mm = 0, pose_error_deg = 0;
};

bool Given(const CLI::App& c, const char* flag) { return c.count(flag) > 0; }

int RunDetection(const CLI::App& c, const RunArgs& a) {
  for (const char* flag : {"--policy", "--model", "--out", "--max-depth", "--max-prob", "--min-prob", "--max-snapshots",
                           "--pose-error-mm", "--pose-error-deg"}) {
    SEEKSIM_THROW_UNLESS(!Given(c, flag), flag << " does not apply to " << a.scenario
                                               << " (kind detection: --trials, --seed, --absent-rate, --width, --height, --noise)");
  }
  DetectionScenario d = LoadDetectionScenario(a.scenario);
  if (Given(c, "--trials")) d.trials = a.trials.trials;
  if (Given(c, "--seed")) d.seed = a.trials.seed;
  if (Given(c, "--absent-rate")) d.absent_rate = a.trials.absent_rate;
  if (Given(c, "--width")) d.width = a.trials.view.width;
  if (Given(c, "--height")) d.height = a.trials.view.height;
  if (Given(c, "--noise")) d.noise = a.noise;
  const DetectionSummary summary = RunDetectionTrials(d, std::cout);
  PrintAndWrite("\n" + FormatDetectionSummary(summary, d), DetectionSummaryJson(summary, d), a.json, std::cout);
  return 0;
}

int RunGreenBox(const CLI::App& c, const RunArgs& a) {
  GreenBoxTrialOptions o = LoadGreenBoxScenario(a.scenario);
  const GreenBoxTrialOptions& given = a.trials;
  if (Given(c, "--trials")) o.trials = given.trials;
  if (Given(c, "--seed")) o.seed = given.seed;
  if (Given(c, "--absent-rate")) o.absent_rate = given.absent_rate;
  if (Given(c, "--policy")) o.policy = given.policy;
  if (Given(c, "--model")) o.model_dir = given.model_dir;
  if (Given(c, "--out")) o.out_dir = given.out_dir;
  if (Given(c, "--max-depth")) o.search.max_depth = given.search.max_depth;
  if (Given(c, "--max-prob")) o.search.max_prob = given.search.max_prob;
  if (Given(c, "--min-prob")) o.search.min_prob = given.search.min_prob;
  if (Given(c, "--max-snapshots")) o.search.max_snapshots = given.search.max_snapshots;
  if (Given(c, "--width")) o.view.width = given.view.width;
  if (Given(c, "--height")) o.view.height = given.view.height;
  if (Given(c, "--noise")) o.view.noise = sim::SensorNoiseOptions::FromName(a.noise);
  if (Given(c, "--pose-error-mm")) o.view.motion.pose_error_position = a.pose_error_mm / 1000;
  if (Given(c, "--pose-error-deg")) o.view.motion.pose_error_angle = a.pose_error_deg * M_PI / 180;
  const GreenBoxSummary summary = RunGreenBoxTrials(o, std::cout);
  PrintAndWrite("\n" + FormatSummary(summary, o), SummaryJson(summary, o), a.json, std::cout);
  if (!o.out_dir.empty() && summary.present > 0 && summary.present < summary.trials) {
    const std::string csv = o.out_dir + "/roc.csv", png = o.out_dir + "/roc.png";
    WriteRocCsv(ComputeRoc(summary.runs), csv);
    PlotRoc(csv, png);
    std::cout << "ROC over MaxProbValue: " << csv << ", " << png << "\n";
  }
  return 0;
}

}  // namespace

Verb AddRunVerb(CLI::App& parent) {
  auto a = std::make_shared<RunArgs>();
  GreenBoxTrialOptions& t = a->trials;
  CLI::App* c = parent.add_subcommand("run", "closed-loop trials of a green_box or detection scenario");
  c->add_option("scenario", a->scenario, "shipped scenario name (st12_green_box, drawer_detection, ...) or YAML file")
      ->required();
  c->add_option("--trials", t.trials)->check(CLI::Range(1, 100000));
  c->add_option("--seed", t.seed);
  c->add_option("--absent-rate", t.absent_rate, "fraction of trials without the target")->check(CLI::Range(0.0, 1.0));
  c->add_option("--policy", t.policy, "best-first | lawnmower | random (green_box)")
      ->check(CLI::IsMember({"best-first", "lawnmower", "random"}));
  c->add_option("--model", t.model_dir, "trained detector (seeksim train-cpt --out; green_box)");
  c->add_option("--out", t.out_dir, "directory for per-trial JSON (green_box)");
  c->add_option("--max-depth", t.search.max_depth, "MAXDEPTH (green_box)")->check(CLI::Range(1, 6));
  c->add_option("--max-prob", t.search.max_prob, "MaxProbValue (green_box)");
  c->add_option("--min-prob", t.search.min_prob, "MinProbValue (green_box)");
  c->add_option("--max-snapshots", t.search.max_snapshots, "snapshot budget (green_box)")->check(CLI::Range(1, 100000));
  c->add_option("--width", t.view.width)->check(CLI::Range(1, 100000));
  c->add_option("--height", t.view.height)->check(CLI::Range(1, 100000));
  AddJsonOption(*c, a->json, "write the summary as JSON");
  c->add_option("--pose-error-mm", a->pose_error_mm, "injected arm pose error, per-axis sigma (mm; green_box)")
      ->check(CLI::Range(0.0, 1000.0));
  c->add_option("--pose-error-deg", a->pose_error_deg, "injected arm pose error, per-axis sigma (deg; green_box)")
      ->check(CLI::Range(0.0, 90.0));
  c->add_option("--noise", a->noise, "sensor model of the robot camera")->check(CLI::IsMember({"none", "xtion"}));
  return {c, [c, a] { return OpenScenario(a->scenario).kind == "detection" ? RunDetection(*c, *a) : RunGreenBox(*c, *a); }};
}

}  // namespace seeksim::scenarios::cli
