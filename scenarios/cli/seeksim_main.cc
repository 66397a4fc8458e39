// The seeksim command line: every verb of verbs.cc under one CLI11 app. Bad input
// (seeksim::Error and every other exception a verb throws) is one line on stderr
// and exit status 1; usage errors are reported by CLI11 with its own non-zero status.

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>
#include <vector>

#include "scenarios/cli/verb.h"
#include "scenarios/experiments/build_info.h"

int main(int argc, char** argv) {
  using namespace seeksim::scenarios;
  CLI::App app{"seeksim: simulation-in-the-loop testbed for task-specific robot perception"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(kVersion) + " (" + kGitRevision + ")");
  CLI::App* bench = app.add_subcommand("bench", "benchmarks, each against a baseline measured in the same run");
  bench->require_subcommand(1);

  std::vector<cli::Verb> verbs;
  for (const cli::VerbEntry& entry : cli::Verbs()) verbs.push_back(entry.add(std::string(entry.parent) == "bench" ? *bench : app));

  CLI11_PARSE(app, argc, argv);
  try {
    for (const cli::Verb& verb : verbs) {
      if (verb.command->parsed()) return verb.run();
    }
  } catch (const std::exception& e) {
    std::cerr << "seeksim: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
