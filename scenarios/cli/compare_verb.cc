// `seeksim compare`: methods (profiles) side by side on the same trials of green_box scenarios
// (trials/comparison.h).

#include <filesystem>
#include <iostream>

#include "scenarios/cli/verb.h"
#include "scenarios/report/trial_plots.h"
#include "scenarios/trials/comparison.h"

namespace seeksim::scenarios::cli {

Verb AddCompareVerb(CLI::App& parent) {
  struct Args {
    std::vector<std::string> profiles = {"paper", "seeksim"}, scenarios;
    std::string json, out = "out/compare";
    int trials = 0;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("compare", "profiles (methods) side by side on the same trials of green_box scenarios");
  c->add_option("--profiles", a->profiles,
                "comma-separated: paper (st12_paper's detector and search), seeksim (st12_green_box's), or a green_box scenario "
                "file whose detector, model and search fields override")
      ->delimiter(',');
  c->add_option("--scenarios", a->scenarios, "comma-separated green_box scenarios (names or YAML files)")->delimiter(',')->required();
  c->add_option("--trials", a->trials, "trials per scenario and profile (default: each scenario's)")->check(WholeIn(1, 100000));
  c->add_option("--out", a->out, "directory for compare.png");
  AddJsonOption(*c, a->json, "write the rows as JSON");
  return {c, [a] {
            const ComparisonReport report = RunComparison(a->scenarios, a->profiles, a->trials, std::cout);
            std::cout << "\n" << FormatComparison(report);
            std::filesystem::create_directories(a->out);
            const std::string png = a->out + "/compare.png";
            PlotComparison(report, png);
            std::cout << "plot: " << png << "\n";
            PrintAndWrite("", a->json.empty() ? nlohmann::json() : ComparisonJson(report), a->json, std::cout);
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli
