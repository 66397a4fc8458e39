#pragma once
// Seed 000's target detection on random views as an Experiment (kind
// detection). Trial i draws from DerivedSeed(seed, i) alone: whether the target
// is there, its placement and the views near the arm's home view. Each view is
// rendered, passed through the sensor model and the injected faults, and the
// real graph detector runs on it; a lost frame or a failed detection is
// recorded and retried from a new view, up to `views` per trial. Success: the
// target found within 5 cm (scored against ground truth), or no detection when
// it is absent.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "detector/graph/target_detector.h"
#include "scenarios/experiments/detection_scenario.h"
#include "scenarios/experiments/experiment.h"
#include "scenarios/setup/target_dataset.h"
#include "scenarios/trials/detection_trials.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios {

class DetectionExperiment final : public Experiment {
 public:
  // Validates the scenario; the detector and the scene load on the first trial.
  explicit DetectionExperiment(DetectionScenario scenario);
  // A shipped scenario's name or a YAML file of kind detection, with the command line's overrides.
  static std::unique_ptr<DetectionExperiment> Load(const std::string& name_or_path, const ExperimentOverrides& overrides = {});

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
  // Trial `index` in full (every view's message); RunTrial's outcome is DetectionOutcome of it.
  DetectionTrial RunDetectionTrial(int index);
  // Every trial in full, one progress line each, and their summary.
  DetectionSummary RunSummary(std::ostream& progress);
  Report RunReport(std::ostream& progress) override;

 protected:
  TrialOutcome DoRunTrial(int index, std::uint64_t seed) override;

 private:
  // The template graph as YAML: the scenario's file or the shipped one, with the point's thresholds.
  std::string TemplateYaml() const;
  void Prepare();
  // One view of a trial: false when it was lost (the reason appended to the trial's messages).
  bool TakeView(DetectionTrial& trial, const Eigen::Vector3d& look, std::mt19937_64& rng);

  DetectionScenario scenario_;
  sim::SensorNoiseOptions noise_;  // scenario_.noise
  std::vector<ParameterValue> template_point_;
  std::unique_ptr<detector::graph::TargetDetector> detector_;
  std::unique_ptr<TargetScene> scene_;
};

}  // namespace seeksim::scenarios
