#pragma once
// The registry of scenario kinds: the one place that maps a scenario file's
// `kind` to its Experiment. Adding a kind means one Experiment implementation
// and one line in experiment_kinds.cc.

#include <memory>
#include <string>
#include <vector>

#include "scenarios/experiments/experiment.h"

namespace seeksim::scenarios::cli {

// The kinds, in the order the registry lists them.
std::vector<std::string> ExperimentKinds();
// A setting some kinds take from the command line (one flag, however many kinds): what the first
// kind's table says of it, and every kind that has it.
struct KindSetting {
  options::FieldInfo info;
  std::vector<std::string> kinds;
  std::vector<std::string> allowed;  // per kind, as its table shows it (the bounds may differ: an image's size)
};
// Every kind's settings with a flag, in the registry's order, one per flag.
std::vector<KindSetting> ExperimentSettings();
// The experiment of a shipped scenario's name or a YAML file, with the command line's overrides;
// throws naming the file and its kind when no experiment runs that kind.
std::unique_ptr<Experiment> MakeExperiment(const std::string& name_or_path, const ExperimentOverrides& overrides = {});

}  // namespace seeksim::scenarios::cli
