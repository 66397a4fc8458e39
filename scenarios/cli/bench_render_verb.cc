// `seeksim bench render`: bare MuJoCo render against the full RGB-D frame (bench/render_benchmark.h).

#include <iostream>

#include "scenarios/bench/render_benchmark.h"
#include "scenarios/cli/verb.h"

namespace seeksim::scenarios::cli {

Verb AddBenchRenderVerb(CLI::App& parent) {
  auto o = std::make_shared<RenderBenchmarkOptions>();
  auto json = std::make_shared<std::string>();
  CLI::App* c = parent.add_subcommand("render", "bare render vs full RGB-D frame");
  c->add_option("--width", o->width)->check(WholeIn(1, 100000));
  c->add_option("--height", o->height)->check(WholeIn(1, 100000));
  c->add_option("--frames", o->frames, "timed frames per scene")->check(WholeIn(1, 100000));
  c->add_option("--scene", o->scenes, "scenes (default: all shipped)");
  AddNoiseOption(*c, o->noise, "the sensor preset to time (default: each scene's own)");
  AddJsonOption(*c, *json);
  return {c, [o, json] {
            const RenderBenchmarkResult r = RunRenderBenchmark(*o);
            PrintAndWrite(FormatTable(r), ToJson(r), *json, std::cout);
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli
