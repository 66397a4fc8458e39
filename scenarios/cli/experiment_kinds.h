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
// The experiment of a shipped scenario's name or a YAML file, with the command line's overrides;
// throws naming the file and its kind when no experiment runs that kind.
std::unique_ptr<Experiment> MakeExperiment(const std::string& name_or_path, const ExperimentOverrides& overrides = {});

}  // namespace seeksim::scenarios::cli
