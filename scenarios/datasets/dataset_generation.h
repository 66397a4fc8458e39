#pragma once
// `seeksim generate` and `seeksim merge`: a labelled BOP dataset of a scenario
// (bop_dataset.h). Frame i is drawn from DerivedSeed(seed, i) alone, so
//  - shard I/N renders the frames i with i % N == I, and merging the N shard
//    outputs gives byte for byte the dataset one process writes;
//  - --workers W runs W shard processes here and merges them;
//  - an interrupted run (even SIGKILL) resumes where it stopped when rerun.

#include <cstdint>
#include <ostream>
#include <string>

namespace seeksim::scenarios {

struct GenerateOptions {
  std::string scenario;          // green_box or detection scenario
  int frames = 100;
  std::string out;
  std::uint64_t seed = 0;        // 0 = the scenario's
  int shard_index = 0, shard_count = 1;
  int workers = 1;               // local worker processes (each a shard), merged at the end
  bool pcd = false;
  std::string split = "train";   // the BOP split folder: train, train_pbr, val, test, ...
  int width = 0, height = 0;     // 0 = the scenario's
  bool terminal = false;         // redraw the progress line
  bool quiet = false;            // no progress line (workers: the parent shows theirs)
};

struct GenerateReport {
  int frames = 0;      // in this output (this shard's when sharded)
  int rendered = 0;    // by this run (the others were there from an interrupted one)
  double wall_s = 0;
  double fps = 0;      // rendered / wall_s
  bool already_complete = false;
};

GenerateReport GenerateDataset(const GenerateOptions& options, std::ostream& progress);

}  // namespace seeksim::scenarios
