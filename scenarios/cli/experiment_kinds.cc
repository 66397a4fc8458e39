#include "scenarios/cli/experiment_kinds.h"

#include <algorithm>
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

struct Kind {
  std::string name;
  Factory make;
  std::vector<options::FieldInfo> (*settings)();
};

const std::vector<Kind>& Kinds() {
  static const std::vector<Kind> kinds = {
      {"green_box", [](const std::string& f, const ExperimentOverrides& o) { return GreenBoxExperiment::Load(f, o); },
       &GreenBoxExperiment::Settings},
      {"detection", [](const std::string& f, const ExperimentOverrides& o) { return DetectionExperiment::Load(f, o); },
       &DetectionExperiment::Settings},
      {"interaction", [](const std::string& f, const ExperimentOverrides& o) { return InteractionExperiment::Load(f, o); },
       &InteractionExperiment::Settings},
  };
  return kinds;
}

}  // namespace

std::vector<std::string> ExperimentKinds() {
  std::vector<std::string> names;
  for (const Kind& k : Kinds()) names.push_back(k.name);
  return names;
}

std::vector<KindSetting> ExperimentSettings() {
  std::vector<KindSetting> settings;
  for (const Kind& k : Kinds()) {
    for (const options::FieldInfo& info : k.settings()) {
      if (info.flag.empty()) continue;
      auto same = std::find_if(settings.begin(), settings.end(), [&](const KindSetting& s) { return s.info.flag == info.flag; });
      if (same == settings.end()) {
        settings.push_back({info, {k.name}, {options::ShowAllowed(info)}});
      } else {
        same->kinds.push_back(k.name);
        same->allowed.push_back(options::ShowAllowed(info));
      }
    }
  }
  return settings;
}

std::unique_ptr<Experiment> MakeExperiment(const std::string& name_or_path, const ExperimentOverrides& overrides) {
  const ScenarioFile file = OpenScenario(name_or_path);
  for (const Kind& k : Kinds()) {
    if (k.name == file.kind) return k.make(file.file, overrides);
  }
  std::string known;
  for (const std::string& k : ExperimentKinds()) known += (known.empty() ? "" : ", ") + k;
  SEEKSIM_THROW(file.file << ": kind '" << file.kind << "' has no experiment (kinds: " << known << ")");
}

}  // namespace seeksim::scenarios::cli
