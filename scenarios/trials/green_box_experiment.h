#pragma once
// Seed 001's green-box search as an Experiment (kind green_box). Trial i draws
// from DerivedSeed(seed, i) alone: whether the box is there (absent_rate), the
// layout (setup/green_box_layout.h), the sensor noise, the pose error and the
// search's own draws. The search runs with the ST12, the ArmRegionAnalyzer and
// the fusion detector; scoring against ground truth happens after it ends.
// Success: a present box declared found within success_error_mm of its true
// centre, or an absent box not declared found.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "detector/fusion/fusion_detector.h"
#include "planner/region_search.h"
#include "scenarios/experiments/experiment.h"
#include "scenarios/experiments/green_box_scenario.h"
#include "scenarios/setup/green_box_setup.h"
#include "scenarios/trials/green_box_trials.h"

namespace seeksim::scenarios {

struct GreenBoxLabelledFrames;
class GreenBoxEpisode;
class RegionJudge;

// The detector the trials of `options` use: options.model_dir, or the one this build trained for
// their camera, from the model cache (trained now, with progress to `progress`, when absent).
std::string GreenBoxModelDir(const GreenBoxTrialOptions& options, std::ostream& progress);

class GreenBoxExperiment final : public Experiment {
 public:
  // Validates the options; the detector (options.model_dir) and the scene load on the first trial.
  explicit GreenBoxExperiment(GreenBoxTrialOptions options);
  // A shipped scenario's name or a YAML file of kind green_box, with the command line's overrides.
  static std::unique_ptr<GreenBoxExperiment> Load(const std::string& name_or_path, const ExperimentOverrides& overrides = {});
  // The settings a command line may give it: its tables' fields (run, camera, arm, search).
  static std::vector<options::FieldInfo> Settings();

  std::string kind() const override { return "green_box"; }
  std::string name() const override { return options_.scenario; }
  std::uint64_t seed() const override { return options_.seed; }
  int trials() const override { return options_.trials; }
  void set_trials(int trials) override { options_.trials = trials; }
  sim::FaultOptions* faults() override { return &options_.view.faults; }
  std::string CheckParameter(const std::string& name) const override;
  // With detector parameters among `names`: reads the frames of set_cpt_dataset's dataset.
  void PrepareGrid(const std::vector<std::string>& names, std::ostream& progress) override;
  // Search parameters apply at once; detector parameters (cut-offs, HSV bounds) make the copy count
  // its CPTs again over the dataset of set_cpt_dataset on its first trial.
  std::unique_ptr<Experiment> At(const std::vector<ParameterValue>& point) const override;

  // The dataset whose frames the CPTs of a point with detector parameters are counted on; read once
  // by PrepareGrid and shared by every point.
  void set_cpt_dataset(const std::string& dataset) { cpt_dataset_ = dataset; }
  const GreenBoxTrialOptions& options() const { return options_; }

  // Trial `index` a look at a time, laid out and its policy's episode started, for an agent that acts
  // itself (the Python environment); its Finish() gives what RunTrial(index) would for the same actions.
  std::unique_ptr<GreenBoxEpisode> BeginTrial(int index);
  // Replaces the scenario's search policy (a user's: a Python callable, a test's script) for every trial.
  void set_policy(std::unique_ptr<planner::SearchPolicy> policy);
  const planner::SearchPolicy* policy() const { return policy_.get(); }
  // A user's detector (a Python callable) to judge every look in place of the fusion detector, which
  // is then not loaded (nor trained); null for the fusion detector again.
  void set_judge(std::shared_ptr<RegionJudge> judge);

  // Trial `index` in full (the search's steps, the layout): the record of RunTrial(index).
  GreenBoxTrial RunGreenBoxTrial(int index);
  // Every trial in full (RunTrials: one progress line each, per-trial JSON into options().out_dir),
  // and their summary.
  GreenBoxSummary RunSummary(std::ostream& progress) { return Summary(RunTrials(progress)); }
  // The summary of a run's outcomes (each holding its GreenBoxTrial).
  GreenBoxSummary Summary(const std::vector<TrialOutcome>& outcomes) const;

 protected:
  // The trial from `seed`; its JSON into options().out_dir when set.
  TrialOutcome DoRunTrial(int index, std::uint64_t seed) override;
  // Summary as `seeksim run` shows it.
  Report Summarize(const std::vector<TrialOutcome>& outcomes) const override;

 private:
  // The detector (unless a judge is set), the policy and the scene, made on first use.
  void Prepare();
  void PrepareDetector();

  GreenBoxTrialOptions options_;
  std::vector<ParameterValue> detector_point_;                // applied to the model on Prepare
  std::string cpt_dataset_;
  std::shared_ptr<const GreenBoxLabelledFrames> cpt_frames_;  // cpt_dataset_'s frames, once read
  // The detector the trials start from, read once by PrepareGrid when a point changes it (its other
  // cut-offs decide which points are valid).
  std::shared_ptr<const detector::fusion::FusionModel> base_model_;
  detector::fusion::FusionModel LoadModel() const;
  std::unique_ptr<detector::fusion::FusionDetector> detector_;
  std::unique_ptr<planner::SearchPolicy> policy_;
  std::shared_ptr<RegionJudge> judge_;
  std::unique_ptr<GreenBoxScene> scene_;
};

}  // namespace seeksim::scenarios
