// `seeksim merge`: joins the shard outputs of `seeksim generate --shard I/N` (datasets/bop_dataset.h).

#include <iostream>

#include "scenarios/cli/verb.h"
#include "scenarios/datasets/bop_dataset.h"

namespace seeksim::scenarios::cli {

Verb AddMergeVerb(CLI::App& parent) {
  struct Args {
    std::string out;
    std::vector<std::string> shards;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("merge", "join the shard outputs of seeksim generate --shard I/N");
  c->add_option("--out", a->out, "merged dataset directory (empty or new)")->required();
  c->add_option("shards", a->shards, "the N shard directories")->required();
  return {c, [a] {
            MergeBopDatasets(a->shards, a->out);
            std::cout << "merged " << a->shards.size() << " shards into " << a->out << "\n";
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli
