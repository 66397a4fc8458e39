// `seeksim bench search`: the green-box search goals against the lawnmower baseline on the
// same seeded trials (bench/search_benchmark.h).

#include <iostream>
#include <sstream>

#include "scenarios/bench/search_benchmark.h"
#include "scenarios/cli/verb.h"
#include "scenarios/experiments/build_info.h"
#include "scenarios/experiments/green_box_scenario.h"

namespace seeksim::scenarios::cli {

namespace {
struct SearchArgs {
  std::string scenario = "st12_green_box", model, json;
  int trials = 0;
  std::uint64_t seed = 0;
  double absent_rate = 0;
};
}  // namespace

Verb AddBenchSearchVerb(CLI::App& parent) {
  auto a = std::make_shared<SearchArgs>();
  CLI::App* c = parent.add_subcommand("search", "green-box search goals against the lawnmower baseline, beside every search policy");
  c->add_option("--scenario", a->scenario, "a green_box scenario (shipped name or YAML file)");
  c->add_option("--trials", a->trials)->check(WholeIn(1, 100000));
  c->add_option("--seed", a->seed);
  c->add_option("--absent-rate", a->absent_rate)->check(NumberIn(0.0, 1.0));
  c->add_option("--model", a->model, "trained detector (default: the scenario's, or the cached one)");
  AddJsonOption(*c, a->json, "write the figures as JSON (headline: ratio)");
  return {c, [c, a] {
            GreenBoxTrialOptions o = LoadGreenBoxScenario(a->scenario);
            if (c->count("--trials")) o.trials = a->trials;
            if (c->count("--seed")) o.seed = a->seed;
            if (c->count("--absent-rate")) o.absent_rate = a->absent_rate;
            if (c->count("--model")) o.model_dir = a->model;
            std::ostringstream quiet;
            const SearchBenchmarkResult r = RunSearchBenchmark(o, quiet);
            std::cout << "green-box search on " << o.scenario << ", " << o.trials << " seeded trials (seed " << o.seed
                      << ", absent rate " << o.absent_rate << "), every search policy on the same trials\n";
            nlohmann::json j = SearchBenchmarkJson(r, o);
            j["git_revision"] = kGitRevision;
            PrintAndWrite(FormatSearchBenchmark(r), j, a->json, std::cout);
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli
