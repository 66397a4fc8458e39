// `seeksim learn-order`: a constraint-checking order learned on a dataset's scene graphs
// (training/dataset_training.h), optionally replayed on a second dataset.

#include <cstdio>
#include <iostream>

#include "detector/graph/check_order.h"
#include "scenarios/cli/verb.h"
#include "scenarios/experiments/build_info.h"
#include "scenarios/training/dataset_training.h"

namespace seeksim::scenarios::cli {
namespace {

std::string OrderTable(const OrderFromDataset& r, const std::string& out) {
  std::string table = r.target + ", " + r.policy + " order learned on " + std::to_string(r.train_frames) + " frames:";
  for (const std::string& c : r.order) table += " " + c;
  char line[256];
  std::snprintf(line, sizeof line, "\n  %-40s %10.4f ms/frame\n", "modelled cost on the training frames", r.train_ms_per_frame);
  table += line;
  if (r.test_frames > 0) {
    std::snprintf(line, sizeof line, "  %-40s %10.4f ms/frame\n  %-40s %10.4f ms/frame  (ratio %.3f)\n",
                  "on the test frames", r.test_ms_per_frame, "file order on the test frames", r.test_file_order_ms_per_frame,
                  r.test_file_order_ms_per_frame > 0 ? r.test_ms_per_frame / r.test_file_order_ms_per_frame : 0.0);
    table += line;
  }
  return table + "wrote " + out + "\n";
}

}  // namespace

Verb AddLearnOrderVerb(CLI::App& parent) {
  struct Args {
    std::string train, test, target = "handle_drawer", policy = "greedy", out, json;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("learn-order", "learn a constraint-checking order on a dataset's scene graphs");
  c->add_option("--dataset", a->train, "training dataset (seeksim generate of a detection scenario)")->required();
  c->add_option("--test", a->test, "a second dataset to replay the order on");
  c->add_option("--target", a->target, "handle_drawer | pointing_hand | template YAML");
  c->add_option("--policy", a->policy, "a check-order policy (greedy: Algorithm 2)")
      ->check(CLI::IsMember(detector::graph::CheckOrderPolicyNames()));
  c->add_option("--out", a->out, "order JSON (with its provenance)")->required();
  AddJsonOption(*c, a->json);
  return {c, [a] {
            const OrderFromDataset r = LearnOrderFromDataset(a->train, a->test, a->target, a->policy, a->out, std::cout);
            const nlohmann::json json = {{"schema_version", 1}, {"git_revision", kGitRevision}, {"target", r.target},
                                         {"policy", r.policy}, {"order", r.order}, {"train_frames", r.train_frames},
                                         {"test_frames", r.test_frames}, {"train_ms_per_frame", r.train_ms_per_frame},
                                         {"test_ms_per_frame", r.test_ms_per_frame},
                                         {"test_file_order_ms_per_frame", r.test_file_order_ms_per_frame}};
            PrintAndWrite(OrderTable(r, a->out), json, a->json, std::cout);
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli
