#pragma once
// What every experiment's trials come to, whatever the kind: one TrialOutcome
// per trial and one Scorecard over them. `run`, `tune`, `robustness`, the
// benchmarks and the report all read these; a kind's own summary (the
// green-box search's travel, the detection's messages) holds a Scorecard and
// adds to it. Scoring against ground truth happens before a TrialOutcome is
// made: the outcome holds only the verdict.

#include <any>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace seeksim::scenarios {

struct TrialOutcome {
  int index = 0;
  std::uint64_t seed = 0;            // DerivedSeed(run seed, index): the trial alone can be rerun
  bool present = false;              // the target was in the scene
  bool success = false;
  int false_positives = 0;           // declared targets where there was none (a FOUND without the box, a false detection)
  int missed = 0;                    // targets present and not declared
  int snapshots = 0;                 // images taken (search snapshots, detection views), lost ones included
  int lost_views = 0;                // frames lost or detections failed (injected faults or not)
  std::optional<double> error_mm;    // a present target declared found: its position error
  std::string error;                 // the trial ended by an error (the simulation, an unreachable view); not a success
  std::string description;           // one line for the progress log: status, snapshots, error
  double wall_s = 0;
  std::any record;                   // the kind's own record of the trial (GreenBoxTrial, DetectionTrial) for its summary
};

struct Scorecard {
  std::string scenario, kind;
  std::uint64_t seed = 0;
  int trials = 0, present = 0;
  double success_rate = 0;
  int false_positives = 0, missed = 0, trial_errors = 0, lost_views = 0;
  double snapshots_mean = 0, snapshots_max = 0;                  // over every trial
  double snapshots_present_median = 0, snapshots_present_max = 0, snapshots_absent_max = 0;
  double error_mm_median = 0, error_mm_p95 = 0;                  // over the trials with an error_mm
  double wall_s_per_trial = 0;
};

// The scorecard of `outcomes` (at least one).
Scorecard ScoreTrials(const std::string& scenario, const std::string& kind, std::uint64_t seed,
                      const std::vector<TrialOutcome>& outcomes);
nlohmann::json ScorecardJson(const Scorecard& score);
// Back from ScorecardJson; throws naming `source` on a missing field.
Scorecard ScorecardFromJson(const nlohmann::json& json, const std::string& source);
// The scorecard as a table, one figure a row.
std::string FormatScorecard(const Scorecard& score);
// The progress line of a trial: "trial i/n: DESCRIPTION[  FAIL] (wall s)".
std::string ProgressLine(const TrialOutcome& outcome, int trials);

}  // namespace seeksim::scenarios
