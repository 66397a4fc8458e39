// `seeksim bench search`: the green-box search goals against the lawnmower baseline on the
// same seeded trials (bench/search_benchmark.h).

#include <iostream>
#include <sstream>

#include "scenarios/bench/search_benchmark.h"
#include "scenarios/cli/verb.h"
#include "scenarios/experiments/build_info.h"

namespace seeksim::scenarios::cli {

Verb AddBenchSearchVerb(CLI::App& parent) {
  auto o = std::make_shared<GreenBoxTrialOptions>();
  auto json = std::make_shared<std::string>();
  CLI::App* c = parent.add_subcommand("search", "green-box search goals against the lawnmower baseline");
  c->add_option("--trials", o->trials)->check(CLI::Range(1, 100000));
  c->add_option("--seed", o->seed);
  c->add_option("--absent-rate", o->absent_rate)->check(CLI::Range(0.0, 1.0));
  c->add_option("--model", o->model_dir, "trained detector");
  AddJsonOption(*c, *json, "write the figures as JSON (headline: ratio)");
  return {c, [o, json] {
            std::ostringstream quiet;
            const SearchBenchmarkResult r = RunSearchBenchmark(*o, quiet);
            std::cout << "green-box search, " << o->trials << " seeded trials (seed " << o->seed << ", absent rate "
                      << o->absent_rate << "), both policies on the same trials\n";
            nlohmann::json j = SearchBenchmarkJson(r, *o);
            j["git_revision"] = kGitRevision;
            PrintAndWrite(FormatSearchBenchmark(r), j, *json, std::cout);
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli
