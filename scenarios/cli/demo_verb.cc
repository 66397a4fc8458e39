// `seeksim demo`: what ./run.sh shows (demo.h).

#include <iostream>

#include "scenarios/cli/demo.h"
#include "scenarios/cli/verb.h"

namespace seeksim::scenarios::cli {

Verb AddDemoVerb(CLI::App& parent) {
  auto options = std::make_shared<DemoOptions>();
  CLI::App* c = parent.add_subcommand("demo", "render every scene, then train and run the green-box search");
  c->add_option("--out", options->out, "output directory");
  c->add_option("--seed", options->seed, "seed of sensor noise, training and trials");
  c->add_option("--trials", options->trials, "closed-loop trials")->check(WholeIn(1, 100000));
  return {c, [options] {
            RunDemo(*options, std::cout);
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli
