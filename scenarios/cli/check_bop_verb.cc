// `seeksim check-bop DIR`: checks a generated dataset against BOP's rules (datasets/bop_check.h);
// exits 1 on any violation.

#include <iostream>

#include "scenarios/cli/verb.h"
#include "scenarios/datasets/bop_check.h"
#include "scenarios/experiments/build_info.h"

namespace seeksim::scenarios::cli {

Verb AddCheckBopVerb(CLI::App& parent) {
  struct Args {
    BopCheckOptions check;
    std::string json;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("check-bop", "check a generated dataset against every rule of the BOP layout");
  c->add_option("dir", a->check.dir, "dataset directory (seeksim generate --out)")->required();
  c->add_option("--depth-tolerance-mm", a->check.depth_tolerance_mm, "model against depth: tolerance in mm")
      ->capture_default_str()->check(NumberIn(0.0, 1000.0));
  c->add_option("--min-agreement", a->check.min_agreement, "share of an instance's points that must agree")
      ->capture_default_str()->check(NumberIn(0.0, 1.0));
  AddJsonOption(*c, a->json, "write frames, instances, objects, violations and each rule's checked / violations / first as JSON");
  return {c, [a] {
            const BopCheckReport r = CheckBopDataset(a->check);
            nlohmann::json j = r.Json();
            j["schema_version"] = 1;
            j["git_revision"] = kGitRevision;
            j["dir"] = a->check.dir;
            PrintAndWrite(r.Table(), j, a->json, std::cout);
            return r.violations() == 0 ? 0 : 1;
          }};
}

}  // namespace seeksim::scenarios::cli
