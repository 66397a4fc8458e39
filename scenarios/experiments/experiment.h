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
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "scenarios/experiments/scorecard.h"
#include "sim/fault_injection.h"

namespace seeksim::scenarios {

// Settings given on the command line over a scenario file's fields. A kind takes those it has and
// throws naming the flag of any other that is set (ApplyOverrides).
struct ExperimentOverrides {
  std::optional<int> trials;
  std::optional<std::uint64_t> seed;
  std::optional<double> absent_rate;
  std::optional<int> width, height;
  std::optional<std::string> noise;            // none | xtion
  std::optional<std::string> policy;           // a search policy's name
  std::optional<std::string> model_dir;        // a trained detector
  std::optional<std::string> out_dir;          // per-trial files
  std::optional<double> pose_error_mm, pose_error_deg;
  std::optional<std::string> sensor;           // colour | rgbd
  // Search settings by their schema name (planner::SearchOptionsSchema), each as its flag's text.
  std::vector<std::pair<std::string, std::string>> search;
  std::optional<std::string> cpt_dataset;      // --dataset: the dataset a tuning point's CPTs are counted on
  // The flags that are set and not in `accepted`, as "--flag" names.
  std::vector<std::string> SetBeyond(const std::vector<std::string>& accepted) const;
};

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

// Throws naming the flags of `overrides` that `kind` (of scenario `name`) has no use for.
void RejectOverrides(const ExperimentOverrides& overrides, const std::vector<std::string>& accepted, const std::string& name,
                     const std::string& kind);

}  // namespace seeksim::scenarios
