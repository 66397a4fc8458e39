// The seeksim command line: every verb of verbs.cc under one CLI11 app. Bad input
// (seeksim::Error and every other exception a verb throws) is one line on stderr
// and exit status 1; usage errors are reported by CLI11, also with status 1.

#include <CLI/CLI.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <pcl/console/print.h>

#include <iostream>
#include <string>
#include <vector>

#include "scenarios/cli/verb.h"
#include "scenarios/datasets/worker_processes.h"
#include "scenarios/experiments/build_info.h"

int main(int argc, char** argv) {
  using namespace seeksim::scenarios;
  TieToParent();
  CLI::App app{"seeksim: simulation-in-the-loop testbed for task-specific robot perception"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(kVersion) + " (" + kGitRevision + ")");
  // Library warnings (OpenCV's "[ WARN:0@...]", PCL's reader lines) stay off stderr unless asked for:
  // an error is one line in seeksim's words.
  bool verbose = false;
  app.add_flag("--verbose", verbose, "let OpenCV's and PCL's own warnings through to stderr");
  app.fallthrough();
  CLI::App* bench = app.add_subcommand("bench", "benchmarks, each against a baseline measured in the same run");
  bench->require_subcommand(1);

  std::vector<cli::Verb> verbs;
  for (const cli::VerbEntry& entry : cli::Verbs()) verbs.push_back(entry.add(std::string(entry.parent) == "bench" ? *bench : app));

  // An unknown verb is named (CLI11 would only say that a subcommand is required).
  bool known = argc < 2 || argv[1][0] == '-';
  for (const CLI::App* verb : app.get_subcommands([](CLI::App*) { return true; })) known = known || verb->check_name(argv[1]);
  if (!known) {
    std::cerr << "seeksim: error: unknown verb '" << argv[1] << "' (seeksim --help lists them)\n";
    return 1;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  if (!verbose) {
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  }
  try {
    cli::CheckParsedNumbers(app);
    for (const cli::Verb& verb : verbs) {
      if (verb.command->parsed()) return verb.run();
    }
  } catch (const std::exception& e) {
    std::cerr << "seeksim: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
