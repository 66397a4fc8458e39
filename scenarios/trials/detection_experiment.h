#pragma once
// Seed 000's target detection on random views as an Experiment (kind
// detection). Trial i draws from DerivedSeed(seed, i) alone: whether the target
// is there, its placement and the views near the arm's home view. Each view is
// rendered, passed through the sensor model and the injected faults, and the
// real graph detector runs on it (detection_episode.h); a lost frame is
// recorded and retried from a new view. A view that finds nothing is followed
// by a second look (planner/next_view.h: the most promising surface of its
// scene graph from elsewhere) while views remain, up to `views` per trial. Success: the
// target found within 5 cm (scored against ground truth), or no detection when
// it is absent.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "detector/graph/target_detector.h"
#include "scenarios/experiments/detection_scenario.h"
#include "scenarios/experiments/experiment.h"
#include "scenarios/setup/target_dataset.h"
#include "scenarios/trials/detection_episode.h"
#include "scenarios/trials/detection_trials.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios {

class DetectionExperiment final : public Experiment {
 public:
  // Validates the scenario; the detector and the scene load on the first trial.
  explicit DetectionExperiment(DetectionScenario scenario);
  // A shipped scenario's name or a YAML file of kind detection, with the command line's overrides.
  static std::unique_ptr<DetectionExperiment> Load(const std::string& name_or_path, const ExperimentOverrides& overrides = {});
  // The settings a command line may give it: DetectionScenarioSchema()'s fields.
  static std::vector<options::FieldInfo> Settings() { return DetectionScenarioSchema().Infos(); }

  std::string kind() const override { return "detection"; }
  std::string name() const override { return scenario_.name; }
  std::uint64_t seed() const override { return scenario_.seed; }
  int trials() const override { return scenario_.trials; }
  void set_trials(int trials) override { scenario_.trials = trials; }
  sim::FaultOptions* faults() override { return &scenario_.faults; }
  // The template's constraint thresholds, NODE.TYPE.FIELD or NODE.TYPE.FIELD[i] (trials/template_parameters.h).
  std::string CheckParameter(const std::string& name) const override;
  std::unique_ptr<Experiment> At(const std::vector<ParameterValue>& point) const override;

  const DetectionScenario& scenario() const { return scenario_; }
  // Called after each trial's placement, before its first view: a set-up of one's own (a test turns
  // the cabinet so that the first view shows only its side). The trial's draws are unchanged.
  void set_after_place(std::function<void(TargetScene&)> after_place) { after_place_ = std::move(after_place); }
  // Trial `index` in full (every view's message): the record of RunTrial(index).
  DetectionTrial RunDetectionTrial(int index);
  // Trial `index` a view at a time (what ActiveViewEnv steps); the experiment plays one trial at a time.
  std::unique_ptr<DetectionEpisode> BeginTrial(int index);
  // Every trial in full (RunTrials: one progress line each), and their summary.
  DetectionSummary RunSummary(std::ostream& progress) { return Summary(RunTrials(progress)); }
  // The summary of a run's outcomes (each holding its DetectionTrial).
  DetectionSummary Summary(const std::vector<TrialOutcome>& outcomes) const;

 protected:
  TrialOutcome DoRunTrial(int index, std::uint64_t seed) override;
  Report Summarize(const std::vector<TrialOutcome>& outcomes) const override;

 private:
  // The template graph as YAML: the scenario's file or the shipped one, with the point's thresholds.
  std::string TemplateYaml() const;
  void Prepare();
  DetectionScenario scenario_;
  sim::SensorNoiseOptions noise_;  // scenario_.noise
  std::vector<ParameterValue> template_point_;
  std::unique_ptr<detector::graph::TargetDetector> detector_;
  std::unique_ptr<TargetScene> scene_;
  std::function<void(TargetScene&)> after_place_;
};

}  // namespace seeksim::scenarios
