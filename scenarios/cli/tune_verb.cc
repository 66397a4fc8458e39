// `seeksim tune`: a grid over search or detector parameters, the Pareto front and a
// recommended setting (trials/tuning.h).

#include <filesystem>
#include <iostream>

#include "scenarios/cli/experiment_kinds.h"
#include "scenarios/cli/verb.h"
#include "scenarios/datasets/worker_processes.h"
#include "scenarios/trials/tuning.h"
#include "sim/frame_io.h"

namespace seeksim::scenarios::cli {

Verb AddTuneVerb(CLI::App& parent) {
  struct Args {
    TuneOptions tune;
    std::vector<std::string> params;
    std::string out = "out/tune", json, shard = "0/1";
    int trials = 0;
  };
  auto a = std::make_shared<Args>();
  TuneOptions& t = a->tune;
  CLI::App* c = parent.add_subcommand("tune", "grid over search parameters: CSV, Pareto front, recommended setting");
  c->add_option("--scenario", t.scenario, "green_box or detection scenario (name or YAML file)")->required();
  c->add_option("--param", a->params, "NAME=VALUES (a,b,c | lo:hi[:step]): MAXDEPTH, MaxProbValue, MinProbValue, ...")
      ->required();
  c->add_option("--trials", a->trials, "trials per point (default: the scenario's)")->check(WholeIn(1, 100000));
  c->add_option("--model", t.model_dir, "trained detector (default: the scenario's)");
  c->add_option("--dataset", t.dataset, "green_box dataset for the CPTs of detector cut-offs (colour_found, ...)");
  c->add_option("--workers", t.workers, "worker processes, each a share of the points")->check(WholeIn(1, 64));
  c->add_option("--out", a->out, "directory for tune.csv");
  AddJsonOption(*c, a->json, "write the points, the front and the recommendation as JSON");
  c->add_option("--shard", a->shard, "I/N: run the points p with p % N == I (workers, Slurm array tasks)");
  c->add_option("--shard-out", t.shard_out, "write this shard's points here (JSON)");
  return {c, [c, a] {
            TuneOptions& tune = a->tune;
            for (const std::string& p : a->params) tune.params.push_back(ParseSweptParameter(p, "--param"));
            std::tie(tune.shard_index, tune.shard_count) = ParseShard(a->shard);
            ExperimentOverrides overrides;
            if (c->count("--trials")) overrides.Set("--trials", std::to_string(a->trials));
            if (!tune.model_dir.empty()) overrides.model_dir = tune.model_dir;
            if (!tune.dataset.empty()) overrides.cpt_dataset = tune.dataset;
            const std::unique_ptr<Experiment> experiment = MakeExperiment(tune.scenario, overrides);
            const TuneReport report = RunTune(*experiment, tune, std::cout);
            if (!tune.shard_out.empty()) return 0;  // a worker's share: its points went to --shard-out
            std::cout << "\n" << FormatTune(report);
            std::filesystem::create_directories(a->out);
            sim::WriteTextAtomically(TuneCsv(report), a->out + "/tune.csv");
            std::cout << "wrote " << a->out << "/tune.csv\n";
            PrintAndWrite("", a->json.empty() ? nlohmann::json() : TuneJson(report), a->json, std::cout);
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli
