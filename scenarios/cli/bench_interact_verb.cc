// `seeksim bench interact`: the whole interaction loop's rate beside the bare render rate
// (bench/interact_benchmark.h).

#include <iostream>

#include "scenarios/bench/interact_benchmark.h"
#include "scenarios/cli/verb.h"

namespace seeksim::scenarios::cli {

Verb AddBenchInteractVerb(CLI::App& parent) {
  auto o = std::make_shared<InteractBenchmarkOptions>();
  auto json = std::make_shared<std::string>();
  CLI::App* c = parent.add_subcommand("interact", "the whole interaction loop's rate beside the bare render rate");
  c->add_option("--scenario", o->scenario, "shipped scenario name or YAML file");
  c->add_option("--width", o->width)->check(WholeIn(16, 4096));
  c->add_option("--height", o->height)->check(WholeIn(16, 4096));
  c->add_flag("--pipelined,!--serial", o->pipelined, "one frame after the other (the default senses frame k + 1 while frame k is detected)");
  AddJsonOption(*c, *json, "write loop_fps, fps, render_fps, ratio, goal_met as JSON");
  return {c, [o, json] {
            const InteractBenchmarkResult r = RunInteractBenchmark(*o);
            PrintAndWrite(FormatInteractBenchmark(r, *o), InteractBenchmarkJson(r, *o), *json, std::cout);
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli
