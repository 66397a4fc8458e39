// `seeksim table3`: seed 000's Table III, checking orders for each target (trials/table3.h).

#include <iostream>

#include "scenarios/cli/verb.h"
#include "scenarios/setup/target_dataset.h"
#include "scenarios/trials/table3.h"

namespace seeksim::scenarios::cli {

Verb AddTable3Verb(CLI::App& parent) {
  auto options = std::make_shared<Table3Options>();
  auto json = std::make_shared<std::string>();
  CLI::App* c = parent.add_subcommand("table3", "seed 000 Table III: checking orders for the handle drawer and the pointing hand");
  c->add_option("--target", options->targets, "targets (default: handle_drawer pointing_hand)")
      ->check(CLI::IsMember(TargetSceneNames()));
  c->add_option("--seed", options->seed);
  c->add_option("--train", options->train_targets, "training frames with the target")->check(WholeIn(1, 10000));
  c->add_option("--test", options->test_targets, "test frames with the target")->check(WholeIn(1, 10000));
  c->add_option("--backgrounds", options->backgrounds, "background frames, half train, half test")->check(WholeIn(0, 10000));
  c->add_option("--random-orders", options->random_orders, "random orders, each timed on every test frame")
      ->check(WholeIn(1, 100000));
  c->add_option("--orders-out", options->orders_out, "directory for the learned orders (JSON)");
  AddJsonOption(*c, *json);
  return {c, [options, json] {
            std::vector<Table3Row> rows;
            for (const std::string& target : options->targets) rows.push_back(RunTable3(target, *options, std::cout));
            PrintAndWrite("\n" + FormatTable3(rows), Table3Json(rows, *options), *json, std::cout);
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli
