// `seeksim bench segment`: the cells plane extraction beside PCL's on the same frames (bench/segment_benchmark.h).

#include <iostream>

#include "scenarios/bench/segment_benchmark.h"
#include "scenarios/cli/verb.h"

namespace seeksim::scenarios::cli {

Verb AddBenchSegmentVerb(CLI::App& parent) {
  auto o = std::make_shared<SegmentBenchmarkOptions>();
  auto json = std::make_shared<std::string>();
  CLI::App* c = parent.add_subcommand("segment", "the cells (CAPE-class) plane extraction beside PCL's on simulated and real frames");
  c->add_option("--frames", o->frames, "simulated views of each Table III target (0: the real frames only)")->check(WholeIn(0, 1000));
  c->add_option("--repeats", o->repeats, "timed runs of each backend on each frame (the median counts)")->check(WholeIn(1, 100));
  c->add_option("--seed", o->seed, "seed of the simulated placements, views and sensor noise");
  c->add_option("--real", o->real_dir, "the real frames' folder (default: ../shared/real beside the checkout, skipped where absent)");
  AddJsonOption(*c, *json, "write cells_ms_median, pcl_ms_median, ratio, plane_iou_median, table_iou_min, coverage_min and frames[] as JSON");
  return {c, [o, json] {
            const SegmentBenchmarkResult r = RunSegmentBenchmark(*o);
            PrintAndWrite(FormatSegmentBenchmark(r), SegmentBenchmarkJson(r, *o), *json, std::cout);
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli
