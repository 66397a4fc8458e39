#include "scenarios/interaction/interaction_experiment.h"

#include <cmath>
#include <sstream>

#include "scenarios/experiments/scenario_fields.h"
#include "scenarios/interaction/interaction_session.h"
#include "sim/check.h"
#include "sim/simulation_error.h"

namespace seeksim::scenarios {

InteractionExperiment::InteractionExperiment(InteractionScenario scenario, int trials)
    : scenario_(std::move(scenario)), trials_(trials) {
  SEEKSIM_THROW_UNLESS(trials_ >= 1, "--trials = " << trials_ << " must be >= 1");
}

namespace {

// How many times a session is run (each trial its own seed): the one setting of the kind that is not
// the scenario file's.
struct SessionRuns {
  int trials = 1;
};

const options::Schema<SessionRuns>& SessionRunsSchema() {
  static const options::Schema<SessionRuns> schema(
      {TrialsRow<SessionRuns>(&SessionRuns::trials, "runs of the scripted session, each from its own seed")});
  return schema;
}

}  // namespace

std::unique_ptr<InteractionExperiment> InteractionExperiment::Load(const std::string& name_or_path,
                                                                   const ExperimentOverrides& v) {
  InteractionScenario s = InteractionScenario::Load(name_or_path);
  SessionRuns runs;
  ApplyOverrides(v, {SettingsTarget(SessionRunsSchema(), runs), SettingsTarget(InteractionScenarioSchema(), s)}, {}, s.name,
                 "interaction");
  return std::make_unique<InteractionExperiment>(std::move(s), runs.trials);
}

std::vector<options::FieldInfo> InteractionExperiment::Settings() {
  std::vector<options::FieldInfo> infos = SessionRunsSchema().Infos();
  const std::vector<options::FieldInfo> scenario = InteractionScenarioSchema().Infos();
  infos.insert(infos.end(), scenario.begin(), scenario.end());
  return infos;
}

std::string InteractionExperiment::CheckParameter(const std::string& name) const {
  SEEKSIM_THROW("--param " << name << ": " << scenario_.name << " is a scripted session (kind interaction), with no tunable parameters");
}

std::unique_ptr<Experiment> InteractionExperiment::At(const std::vector<ParameterValue>& point) const {
  SEEKSIM_THROW_UNLESS(point.empty(), scenario_.name << ": a scripted session has no tunable parameters");
  return std::make_unique<InteractionExperiment>(scenario_, trials_);
}

TrialOutcome InteractionExperiment::DoRunTrial(int, std::uint64_t seed) {
  InteractionScenario s = scenario_;
  s.seed = seed;
  InteractionRunOptions options;
  options.write_frames = options.write_video = false;
  std::ostringstream quiet;
  TrialOutcome o;
  o.present = true;  // the person is there and points
  try {
    const InteractionResult r = RunInteraction(s, options, quiet);
    o.success = r.passed;
    o.snapshots = static_cast<int>(r.frames.size());
    o.missed = r.command ? 0 : 1;
    if (std::isfinite(r.median_fingertip_error_m)) o.error_mm = 1000 * r.median_fingertip_error_m;
    std::ostringstream d;
    d << (r.command ? *r.command : "no command") << ", hand detected in " << r.detected_frames << " of " << r.frames.size()
      << " frames";
    o.description = d.str();
  } catch (const sim::SimulationError& e) {
    o.error = e.what();
    o.description = std::string("ERROR ") + e.what();
  }
  return o;
}

}  // namespace seeksim::scenarios
