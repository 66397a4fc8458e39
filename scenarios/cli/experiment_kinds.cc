#include "scenarios/cli/experiment_kinds.h"

#include <functional>
#include <utility>

#include "scenarios/experiments/scenario_file.h"
#include "scenarios/interaction/interaction_experiment.h"
#include "scenarios/trials/detection_experiment.h"
#include "scenarios/trials/green_box_experiment.h"
#include "sim/check.h"

namespace seeksim::scenarios::cli {
namespace {

using Factory = std::function<std::unique_ptr<Experiment>(const std::string&, const ExperimentOverrides&)>;

const std::vector<std::pair<std::string, Factory>>& Kinds() {
  static const std::vector<std::pair<std::string, Factory>> kinds = {
      {"green_box", [](const std::string& f, const ExperimentOverrides& o) { return GreenBoxExperiment::Load(f, o); }},
      {"detection", [](const std::string& f, const ExperimentOverrides& o) { return DetectionExperiment::Load(f, o); }},
      {"interaction", [](const std::string& f, const ExperimentOverrides& o) { return InteractionExperiment::Load(f, o); }},
  };
  return kinds;
}

}  // namespace

std::vector<std::string> ExperimentKinds() {
  std::vector<std::string> names;
  for (const auto& [kind, factory] : Kinds()) names.push_back(kind);
  return names;
}

std::unique_ptr<Experiment> MakeExperiment(const std::string& name_or_path, const ExperimentOverrides& overrides) {
  const ScenarioFile file = OpenScenario(name_or_path);
  for (const auto& [kind, factory] : Kinds()) {
    if (kind == file.kind) return factory(file.file, overrides);
  }
  std::string known;
  for (const std::string& k : ExperimentKinds()) known += (known.empty() ? "" : ", ") + k;
  SEEKSIM_THROW(file.file << ": kind '" << file.kind << "' has no experiment (kinds: " << known << ")");
}

}  // namespace seeksim::scenarios::cli
