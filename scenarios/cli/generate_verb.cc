// `seeksim generate`: a labelled dataset of a scenario in the BOP layout (datasets/dataset_generation.h).

#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "scenarios/cli/verb.h"
#include "scenarios/datasets/dataset_generation.h"
#include "scenarios/datasets/worker_processes.h"
#include "scenarios/experiments/build_info.h"

namespace seeksim::scenarios::cli {
namespace {

std::string GenerateTable(const GenerateOptions& gen, const GenerateReport& r) {
  char line[200];
  std::snprintf(line, sizeof line, "  %-24s %10d\n  %-24s %10d\n  %-24s %10.2f\n  %-24s %10.2f\n", "frames", r.frames,
                "rendered by this run", r.rendered, "wall s", r.wall_s, "frames per second", r.fps);
  return gen.out + (r.already_complete ? ": already complete\n" : ":\n") + line;
}

}  // namespace

Verb AddGenerateVerb(CLI::App& parent) {
  struct Args {
    GenerateOptions gen;
    std::string shard = "0/1", json;
  };
  auto a = std::make_shared<Args>();
  GenerateOptions& g = a->gen;
  CLI::App* c = parent.add_subcommand("generate", "render a labelled dataset of a scenario in the BOP layout");
  c->add_option("--scenario", g.scenario, "green_box or detection scenario (name or YAML file)")->required();
  c->add_option("--frames", g.frames, "frames in the whole dataset")->check(WholeIn(1, 10000000));
  c->add_option("--out", g.out, "dataset directory (rerun with the same arguments to resume)")->required();
  c->add_option("--shard", a->shard, "I/N: this process renders frames i with i % N == I (seeksim merge joins them)");
  c->add_option("--workers", g.workers, "local worker processes, merged at the end")->check(WholeIn(1, 64));
  c->add_option("--seed", g.seed, "seed (default: the scenario's)");
  c->add_option("--width", g.width, "override the scenario's image width")->check(WholeIn(16, 1280));
  c->add_option("--height", g.height, "override the scenario's image height")->check(WholeIn(16, 960));
  c->add_flag("--pcd", g.pcd, "also write each frame's cloud (cloud/NNNNNN.pcd)");
  c->add_option("--split", g.split, "the BOP split folder the scene is written in (train, train_pbr, val, test, ...)")->capture_default_str();
  AddJsonOption(*c, a->json, "write frames, rendered, wall_s, fps as JSON");
  c->add_flag("--quiet", g.quiet, "no progress line");
  return {c, [a] {
            GenerateOptions& gen = a->gen;
            std::tie(gen.shard_index, gen.shard_count) = ParseShard(a->shard);
            gen.terminal = isatty(STDERR_FILENO);
            const GenerateReport r = GenerateDataset(gen, std::cerr);
            const nlohmann::json json = {{"schema_version", 1}, {"git_revision", kGitRevision}, {"scenario", gen.scenario},
                                         {"out", gen.out}, {"shard", a->shard}, {"workers", gen.workers},
                                         {"frames", r.frames}, {"rendered", r.rendered}, {"wall_s", r.wall_s},
                                         {"fps", r.fps}, {"already_complete", r.already_complete}};
            PrintAndWrite(GenerateTable(gen, r), json, a->json, std::cout);
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli
