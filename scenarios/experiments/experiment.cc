#include "scenarios/experiments/experiment.h"

#include <algorithm>
#include <chrono>

#include "scenarios/experiments/derived_seed.h"
#include "sim/check.h"
#include "sim/simulation_error.h"

namespace seeksim::scenarios {

std::vector<std::string> ExperimentOverrides::SetBeyond(const std::vector<std::string>& accepted) const {
  std::vector<std::pair<std::string, bool>> flags;
  for (const auto& [flag, text] : settings) flags.emplace_back(flag, true);
  flags.insert(flags.end(), {{"--noise", noise.has_value()},
                             {"--policy", policy.has_value()},
                             {"--model", model_dir.has_value()},
                             {"--out", out_dir.has_value()},
                             {"--dataset", cpt_dataset.has_value()}});
  std::vector<std::string> beyond;
  for (const auto& [flag, set] : flags) {
    if (set && std::find(accepted.begin(), accepted.end(), flag) == accepted.end()) beyond.push_back(flag);
  }
  return beyond;
}

void ApplyOverrides(const ExperimentOverrides& overrides, const std::vector<SettingsTarget>& targets,
                    const std::vector<std::string>& typed, const std::string& name, const std::string& kind) {
  std::vector<std::string> accepted;
  for (const SettingsTarget& t : targets) accepted.insert(accepted.end(), t.flags().begin(), t.flags().end());
  accepted.insert(accepted.end(), typed.begin(), typed.end());
  const std::vector<std::string> beyond = overrides.SetBeyond(accepted);
  if (!beyond.empty()) {
    std::string list;
    for (const std::string& f : accepted) list += (list.empty() ? "" : ", ") + f;
    SEEKSIM_THROW(beyond.front() << " does not apply to " << name << " (kind " << kind << ": "
                                 << (list.empty() ? "no options" : list) << ")");
  }
  for (const auto& [flag, text] : overrides.settings) {
    for (const SettingsTarget& t : targets) {
      if (t.Apply(flag, text)) break;
    }
  }
}

TrialOutcome Experiment::RunTrial(int index) {
  SEEKSIM_THROW_UNLESS(index >= 0 && index < trials(), name() << ": trial " << index << " is not in [0, " << trials() << ")");
  const auto t0 = std::chrono::steady_clock::now();
  const std::uint64_t trial_seed = DerivedSeed(seed(), index);
  TrialOutcome outcome;
  try {
    outcome = DoRunTrial(index, trial_seed);
  } catch (const sim::SimulationError& e) {
    outcome = TrialOutcome{};
    outcome.error = e.what();
    outcome.description = std::string("ERROR ") + e.what();
  } catch (const std::exception& e) {
    SEEKSIM_THROW(name() << ": trial " << index << " (seed " << trial_seed << "): " << e.what());
  }
  outcome.index = index;
  outcome.seed = trial_seed;
  // The kind's own time, where it measured one without its one-off preparation (loading a model).
  if (outcome.wall_s == 0) outcome.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return outcome;
}

std::vector<TrialOutcome> Experiment::RunTrials(std::ostream& progress) {
  SEEKSIM_THROW_UNLESS(trials() >= 1, name() << ": --trials = " << trials() << " must be >= 1");
  std::vector<TrialOutcome> outcomes;
  for (int i = 0; i < trials(); ++i) {
    outcomes.push_back(RunTrial(i));
    progress << ProgressLine(outcomes.back(), trials()) << std::flush;
  }
  return outcomes;
}

void Experiment::PrepareGrid(const std::vector<std::string>&, std::ostream&) {}

Experiment::Report Experiment::Summarize(const std::vector<TrialOutcome>& outcomes) const {
  Report r;
  r.score = ScoreTrials(name(), kind(), seed(), outcomes);
  r.json = ScorecardJson(r.score);
  r.table = FormatScorecard(r.score);
  return r;
}

}  // namespace seeksim::scenarios
