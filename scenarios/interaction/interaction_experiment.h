#pragma once
// A scripted pointing session (seed 000 section VII) as an Experiment (kind
// interaction): trial i is the whole session run closed loop with the seed
// DerivedSeed(seed, i) (sensor noise, and the perception views' draws), scored
// by whether it emitted the command the scenario expects at the time the
// script implies. `seeksim interact` runs one session with the scenario's own
// seed and writes its frames and video; this runs sessions for their scorecard.

#include <memory>
#include <string>

#include "scenarios/experiments/experiment.h"
#include "scenarios/experiments/interaction_scenario.h"

namespace seeksim::scenarios {

class InteractionExperiment final : public Experiment {
 public:
  explicit InteractionExperiment(InteractionScenario scenario, int trials = 1);
  // A shipped scenario's name or a YAML file of kind interaction: --trials, --seed, --width and --height
  // apply; other overrides are errors.
  static std::unique_ptr<InteractionExperiment> Load(const std::string& name_or_path, const ExperimentOverrides& overrides = {});
  // The settings a command line may give it: the runs of the session, and the scenario's table.
  static std::vector<options::FieldInfo> Settings();

  std::string kind() const override { return "interaction"; }
  std::string name() const override { return scenario_.name; }
  std::uint64_t seed() const override { return scenario_.seed; }
  int trials() const override { return trials_; }
  void set_trials(int trials) override { trials_ = trials; }
  sim::FaultOptions* faults() override { return nullptr; }  // a session injects no faults
  // A session has no tunable parameters: throws.
  std::string CheckParameter(const std::string& name) const override;
  std::unique_ptr<Experiment> At(const std::vector<ParameterValue>& point) const override;

 protected:
  TrialOutcome DoRunTrial(int index, std::uint64_t seed) override;

 private:
  InteractionScenario scenario_;
  int trials_ = 1;
};

}  // namespace seeksim::scenarios
