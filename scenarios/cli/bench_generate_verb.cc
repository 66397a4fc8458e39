// `seeksim bench generate`: dataset frames per second with 1 and 2 workers beside the bare
// render rate (bench/generate_benchmark.h).

#include <iostream>

#include "scenarios/bench/generate_benchmark.h"
#include "scenarios/cli/verb.h"

namespace seeksim::scenarios::cli {

Verb AddBenchGenerateVerb(CLI::App& parent) {
  auto o = std::make_shared<GenerateBenchmarkOptions>();
  auto json = std::make_shared<std::string>();
  CLI::App* c = parent.add_subcommand("generate", "dataset fps with 1 and 2 workers beside the bare render rate");
  c->add_option("--frames", o->frames)->check(WholeIn(4, 100000));
  c->add_option("--width", o->width)->check(WholeIn(16, 1280));
  c->add_option("--height", o->height)->check(WholeIn(16, 960));
  AddJsonOption(*c, *json, "write the figures as JSON (headline ratio: 1 worker / bare)");
  return {c, [o, json] {
            const GenerateBenchmarkResult r = RunGenerateBenchmark(*o);
            PrintAndWrite(FormatGenerateBenchmark(r), GenerateBenchmarkJson(r), *json, std::cout);
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli
