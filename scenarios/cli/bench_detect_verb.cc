// `seeksim bench detect`: whole graph detection beside the bare segmentation (bench/detect_benchmark.h).

#include <iostream>

#include "scenarios/bench/detect_benchmark.h"
#include "scenarios/cli/verb.h"
#include "scenarios/setup/target_dataset.h"

namespace seeksim::scenarios::cli {

Verb AddBenchDetectVerb(CLI::App& parent) {
  auto o = std::make_shared<DetectBenchmarkOptions>();
  auto json = std::make_shared<std::string>();
  CLI::App* c = parent.add_subcommand("detect", "whole graph detection beside the bare segmentation");
  c->add_option("--frames", o->frames)->check(WholeIn(1, 100000));
  c->add_option("--width", o->width)->check(WholeIn(1, 100000));
  c->add_option("--height", o->height)->check(WholeIn(1, 100000));
  AddJsonOption(*c, *json, "write detect_ms and segment_ms as JSON");
  c->add_option("--order", o->order_file, "check order JSON (seeksim table3 --orders-out)");
  c->add_option("--target", o->target, "handle_drawer | pointing_hand")->check(CLI::IsMember(TargetSceneNames()));
  c->add_option("--method", o->method, "plane segmentation: pcl | opencv | cells")->check(CLI::IsMember({"pcl", "opencv", "cells"}));
  return {c, [o, json] {
            const DetectBenchmarkResult r = RunDetectBenchmark(*o);
            PrintAndWrite(FormatDetectBenchmark(r, *o), DetectBenchmarkJson(r, *o), *json, std::cout);
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli
