// `seeksim bench sweep-point`: one 100-trial green-box sweep point against a minute
// (bench/sweep_point_benchmark.h).

#include <iostream>

#include "scenarios/bench/sweep_point_benchmark.h"
#include "scenarios/cli/verb.h"

namespace seeksim::scenarios::cli {

Verb AddBenchSweepPointVerb(CLI::App& parent) {
  auto o = std::make_shared<SweepPointBenchmarkOptions>();
  auto json = std::make_shared<std::string>();
  CLI::App* c = parent.add_subcommand("sweep-point", "one 100-trial green-box sweep point against 1 minute");
  c->add_option("--scenario", o->scenario, "a green_box scenario (default st12_green_box)");
  c->add_option("--trials", o->trials)->check(WholeIn(1, 100000));
  c->add_option("--model", o->model_dir, "trained detector (default: the scenario's)");
  AddJsonOption(*c, *json);
  return {c, [o, json] {
            const SweepPointBenchmarkResult r = RunSweepPointBenchmark(*o);
            PrintAndWrite(FormatSweepPointBenchmark(r), SweepPointBenchmarkJson(r), *json, std::cout);
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli
