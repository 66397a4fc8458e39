#pragma once
// One scenario kind's experiment behind one interface. An Experiment is loaded
// from a scenario file (with command-line overrides), validated, and runs trial
// i from DerivedSeed(seed(), i) alone, so any trial can be rerun, sharded or
// swept; every trial ends in a TrialOutcome and a run in a Scorecard. `run`,
// `tune`, `robustness` and the benchmarks use only this interface; adding a
// scenario kind means one implementation and one line in the CLI's registry
// (scenarios/cli/experiment_kinds.cc).
//
// Implementations: trials/green_box_experiment.h (seed 001's search),
// trials/detection_experiment.h (seed 000's detection on random views),
// interaction/interaction_experiment.h (a scripted pointing session).

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "scenarios/experiments/scorecard.h"
#include "sim/check.h"
#include "sim/fault_injection.h"
#include "sim/option_schema.h"

namespace seeksim::scenarios {

// The kind's record of a trial (TrialOutcome::record, as its DoRunTrial left it); throws naming the
// scenario `name` and the trial when the outcome has none of that type (the trial ended before its kind
// made one).
template <class Record>
const Record& RecordOf(const TrialOutcome& outcome, const std::string& name) {
  const Record* record = std::any_cast<Record>(&outcome.record);
  SEEKSIM_THROW_UNLESS(record, name << ": trial " << outcome.index << " has no record: " << outcome.error);
  return *record;
}

// Settings given on the command line over a scenario file's fields. The numbers, switches and choices
// are `settings` by flag, each read by the kind's option tables (SettingsTarget) with the checks and
// messages a scenario file's value gets; the names of files and strategies are typed. A kind takes
// those it has and throws naming the flag of any other that is set (ApplyOverrides).
struct ExperimentOverrides {
  std::vector<std::pair<std::string, std::string>> settings;  // {"--max-depth", "4"}, in the command line's order
  std::optional<std::string> noise;            // a preset (sim::NoisePresets) or a preset .yaml file
  std::optional<std::string> policy;           // a search policy's name
  std::optional<std::string> model_dir;        // a trained detector
  std::optional<std::string> out_dir;          // per-trial files
  std::optional<std::string> cpt_dataset;      // --dataset: the dataset a tuning point's CPTs are counted on
  void Set(const std::string& flag, const std::string& text) { settings.emplace_back(flag, text); }
  // The flags that are set and not in `accepted`, as "--flag" names.
  std::vector<std::string> SetBeyond(const std::vector<std::string>& accepted) const;
};

// One options table over one struct of a kind's: the command line's settings it has flags for.
class SettingsTarget {
 public:
  template <class Options>
  SettingsTarget(const options::Schema<Options>& schema, Options& options) {
    for (const auto& f : schema.fields()) {
      if (!f.info.flag.empty()) flags_.push_back(f.info.flag);
    }
    set_ = [&schema, &options](const std::string& flag, const std::string& text) {
      for (const auto& f : schema.fields()) {
        if (f.info.flag == flag) {
          schema.Set(options, f.info.name, text, flag);
          return true;
        }
      }
      return false;
    };
  }
  const std::vector<std::string>& flags() const { return flags_; }
  // Sets the field with `flag` from `text`; false when the table has no such flag.
  bool Apply(const std::string& flag, const std::string& text) const { return set_(flag, text); }

 private:
  std::vector<std::string> flags_;
  std::function<bool(const std::string&, const std::string&)> set_;
};

// Applies `overrides` to a kind's scenario `name`: each setting to the first of `targets` with its flag.
// Throws naming the first flag of `overrides` that neither a target nor `typed` (the typed flags the
// kind takes: --noise, --policy, --model, --out, --dataset) accepts, and the kind's flags.
void ApplyOverrides(const ExperimentOverrides& overrides, const std::vector<SettingsTarget>& targets,
                    const std::vector<std::string>& typed, const std::string& name, const std::string& kind);

// One value of a tuning grid's point.
struct ParameterValue {
  std::string name;
  double value = 0;
};

class Experiment {
 public:
  virtual ~Experiment() = default;

  virtual std::string kind() const = 0;
  virtual std::string name() const = 0;
  virtual std::uint64_t seed() const = 0;
  virtual int trials() const = 0;
  virtual void set_trials(int trials) = 0;

  // The faults every trial injects, which robustness sets one at a time; null when the kind injects none.
  virtual sim::FaultOptions* faults() = 0;

  // Throws naming `name` and this kind's tunable parameters unless a tuning grid may set it; returns
  // the parameter's one name (MAXDEPTH and max_depth are one parameter).
  virtual std::string CheckParameter(const std::string& name) const = 0;
  // Reads once what the points of a grid over `names` share (a dataset to count CPTs on), before any
  // At; the default needs nothing.
  virtual void PrepareGrid(const std::vector<std::string>& names, std::ostream& progress);
  // A copy of this experiment at the grid point `point`; throws seeksim::Error when the point is not
  // valid (a tuning grid leaves it out and says why).
  virtual std::unique_ptr<Experiment> At(const std::vector<ParameterValue>& point) const = 0;

  // Trial `index` (0 <= index < trials()): DoRunTrial(index, DerivedSeed(seed(), index)), timed
  // (unless the kind timed it itself, leaving out its one-off preparation). A
  // sim::SimulationError ends the trial as an error (an outcome, counted in trial_errors); any other
  // exception escapes as seeksim::Error naming the scenario, the trial and its seed.
  TrialOutcome RunTrial(int index);
  // Every trial in order, one progress line each: the one trial loop of every kind.
  std::vector<TrialOutcome> RunTrials(std::ostream& progress);

  // What `seeksim run` shows of a whole run: the scorecard, the kind's table and JSON (which hold the
  // scorecard's figures under the kind's keys).
  struct Report {
    Scorecard score;
    std::string table;
    nlohmann::json json;
  };
  // Every trial (RunTrials), summarized in the kind's terms (Summarize).
  Report Run(std::ostream& progress) { return Summarize(RunTrials(progress)); }

 protected:
  // The trial from `seed` alone, its record in the outcome's `record` for Summarize. `index` only
  // names the trial (and picks a grid's entry where the scenario lists positions). Records a
  // sim::SimulationError as the trial's error where it has more to keep than RunTrial would.
  virtual TrialOutcome DoRunTrial(int index, std::uint64_t seed) = 0;
  // The report of a run from its trials' outcomes, in order; the default is the bare scorecard.
  virtual Report Summarize(const std::vector<TrialOutcome>& outcomes) const;
};

}  // namespace seeksim::scenarios
