#include "scenarios/trials/green_box_experiment.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <random>

#include "scenarios/experiments/derived_seed.h"
#include "scenarios/training/model_cache.h"
#include "scenarios/experiments/statistics.h"
#include "scenarios/experiments/scenario_file.h"
#include "scenarios/setup/green_box_layout.h"
#include "scenarios/training/dataset_training.h"
#include "scenarios/trials/arm_region_analyzer.h"
#include "scenarios/trials/green_box_episode.h"
#include "scenarios/trials/green_box_parameters.h"
#include "scenarios/trials/green_box_trial_json.h"
#include "scenarios/trials/roc.h"
#include "sim/frame_io.h"
#include "sim/check.h"
#include "sim/sensor_noise.h"
#include "sim/simulation_error.h"

namespace seeksim::scenarios {

GreenBoxExperiment::GreenBoxExperiment(GreenBoxTrialOptions options) : options_(std::move(options)) {
  GreenBoxRunSchema().Validate(options_, "green_box");
  GreenBoxCameraSchema().Validate(options_, "green_box.camera");
  GreenBoxArmSchema().Validate(options_, "green_box.arm");
  options_.search.Validate();
}

std::unique_ptr<GreenBoxExperiment> GreenBoxExperiment::Load(const std::string& name_or_path, const ExperimentOverrides& v) {
  GreenBoxTrialOptions o = LoadGreenBoxScenario(name_or_path);
  ApplyOverrides(v,
                 {SettingsTarget(GreenBoxRunSchema(), o), SettingsTarget(GreenBoxCameraSchema(), o), SettingsTarget(GreenBoxArmSchema(), o),
                  SettingsTarget(planner::SearchOptionsSchema(), o.search)},
                 {"--noise", "--policy", "--model", "--out", "--dataset"}, o.scenario, "green_box");
  if (v.policy) o.policy = *v.policy;
  if (v.model_dir) o.model_dir = *v.model_dir;
  if (v.out_dir) o.out_dir = *v.out_dir;
  if (v.noise) o.view.noise = sim::SensorNoiseOptions::FromName(*v.noise);
  auto experiment = std::make_unique<GreenBoxExperiment>(std::move(o));
  if (v.cpt_dataset) experiment->set_cpt_dataset(*v.cpt_dataset);
  return experiment;
}

std::vector<options::FieldInfo> GreenBoxExperiment::Settings() {
  std::vector<options::FieldInfo> infos = GreenBoxRunSchema().Infos();
  for (const auto& more : {GreenBoxCameraSchema().Infos(), GreenBoxArmSchema().Infos(), planner::SearchOptionsSchema().Infos()}) {
    infos.insert(infos.end(), more.begin(), more.end());
  }
  return infos;
}

std::string GreenBoxExperiment::CheckParameter(const std::string& name) const {
  const std::string canonical = CanonicalGreenBoxParameter(name);
  SEEKSIM_THROW_UNLESS(!IsDetectorParameter(name) || !cpt_dataset_.empty(),
                       "tune: the detector's cut-offs change its CPTs, which are counted again for every point: give "
                       "--dataset (a green_box dataset of seeksim generate)");
  return canonical;
}

void GreenBoxExperiment::PrepareGrid(const std::vector<std::string>& names, std::ostream& progress) {
  for (const std::string& name : names) CheckParameter(name);
  if (cpt_frames_ || std::none_of(names.begin(), names.end(), [](const std::string& n) { return IsDetectorParameter(n); })) return;
  cpt_frames_ = std::make_shared<const GreenBoxLabelledFrames>(LoadGreenBoxFrames(cpt_dataset_));
  progress << "  " << cpt_dataset_ << ": " << cpt_frames_->frames.size() << " training frames for the CPTs\n";
  base_model_ = std::make_shared<const detector::fusion::FusionModel>(LoadModel());
}

std::unique_ptr<Experiment> GreenBoxExperiment::At(const std::vector<ParameterValue>& point) const {
  GreenBoxTrialOptions o = options_;
  o.out_dir.clear();
  // The cut-offs and bounds validated with the other values of the model the points change.
  detector::fusion::FusionModel check;
  if (base_model_) check = *base_model_;
  std::vector<ParameterValue> detector_point;
  for (const ParameterValue& p : point) {
    ApplySearchParameter(o, p.name, p.value);
    if (!IsDetectorParameter(p.name)) continue;
    ApplyDetectorParameter(check, p.name, p.value);
    detector_point.push_back(p);
  }
  ValidateDetectorParameters(check);
  SEEKSIM_THROW_UNLESS(detector_point.empty() || cpt_frames_, "GreenBoxExperiment::At: detector parameters without PrepareGrid");
  auto copy = std::make_unique<GreenBoxExperiment>(std::move(o));
  copy->detector_point_ = std::move(detector_point);
  copy->cpt_dataset_ = cpt_dataset_;
  copy->cpt_frames_ = cpt_frames_;
  copy->base_model_ = base_model_;
  return copy;
}

std::string GreenBoxModelDir(const GreenBoxTrialOptions& o, std::ostream& progress) {
  if (!o.model_dir.empty()) return o.model_dir;
  // The detector trained for this camera by this build, trained now on first use.
  GreenBoxTrainingOptions train = GreenBoxTrainingOptions::ForProfile(o.detector);
  train.width = o.view.width;
  train.height = o.view.height;
  train.noise = o.view.noise;
  train.floors = o.world.floors;  // the background of every floor the trials may lay
  return CachedGreenBoxModel(train, DefaultCacheRoot(), progress);
}

detector::fusion::FusionModel GreenBoxExperiment::LoadModel() const {
  const std::string dir = GreenBoxModelDir(options_, std::cerr);
  detector::fusion::FusionModel model = detector::fusion::FusionModel::Load(dir);
  SEEKSIM_THROW_UNLESS(model.profile == options_.detector,
                       dir << "/model.json is a '" << detector::fusion::ProfileName(model.profile) << "' detector, but scenario '"
                           << options_.scenario << "' runs detector '" << detector::fusion::ProfileName(options_.detector)
                           << "' (set detector: " << detector::fusion::ProfileName(model.profile) << " or --detector, or give a "
                           << detector::fusion::ProfileName(options_.detector) << " model)");
  return model;
}

void GreenBoxExperiment::Prepare() {
  // The fusion detector only where no user's detector judges the looks (it may need training).
  if (!detector_ && !judge_) PrepareDetector();
  if (scene_) return;
  if (!policy_) policy_ = planner::MakeSearchPolicy(options_.policy);
  scene_ = std::make_unique<GreenBoxScene>(GreenBoxScene::Load());
}

void GreenBoxExperiment::PrepareDetector() {
  detector::fusion::FusionModel model = base_model_ ? *base_model_ : LoadModel();
  if (!detector_point_.empty()) {
    // The cut-offs decide which level each score falls in, so the CPTs are counted again with them.
    for (const ParameterValue& p : detector_point_) ApplyDetectorParameter(model, p.name, p.value);
    model.cpt = CountCpt(model, cpt_frames_->frames, cpt_frames_->poses, cpt_frames_->truths, options_.view.border, nullptr);
  }
  detector_ = std::make_unique<detector::fusion::FusionDetector>(std::move(model));
}

std::unique_ptr<GreenBoxEpisode> GreenBoxExperiment::BeginTrial(int index) {
  SEEKSIM_THROW_UNLESS(index >= 0 && index < trials(), name() << ": trial " << index << " is not one of its " << trials() << " trials");
  Prepare();
  return std::make_unique<GreenBoxEpisode>(options_, *scene_, detector_.get(), judge_.get(), *policy_, index, DerivedSeed(seed(), index));
}

void GreenBoxExperiment::set_judge(std::shared_ptr<RegionJudge> judge) { judge_ = std::move(judge); }

void GreenBoxExperiment::set_policy(std::unique_ptr<planner::SearchPolicy> policy) {
  SEEKSIM_THROW_UNLESS(policy, name() << ": set_policy without a policy");
  policy_ = std::move(policy);
}

TrialOutcome GreenBoxExperiment::DoRunTrial(int index, std::uint64_t seed) {
  Prepare();
  GreenBoxEpisode episode(options_, *scene_, detector_.get(), judge_.get(), *policy_, index, seed);
  episode.Drive(*policy_);
  return episode.Finish();
}

GreenBoxTrial GreenBoxExperiment::RunGreenBoxTrial(int index) {
  return RecordOf<GreenBoxTrial>(RunTrial(index), name());
}

GreenBoxSummary GreenBoxExperiment::Summary(const std::vector<TrialOutcome>& outcomes) const {
  const GreenBoxTrialOptions& o = options_;
  GreenBoxSummary summary;
  double travel = 0;
  for (const TrialOutcome& outcome : outcomes) {
    summary.runs.push_back(RecordOf<GreenBoxTrial>(outcome, name()));
    travel += summary.runs.back().result.travel_m;
  }
  summary.score = ScoreTrials(o.scenario, kind(), o.seed, outcomes);
  summary.travel_m_per_trial = travel / static_cast<double>(outcomes.size());
  std::vector<double> yaw;
  for (const GreenBoxTrial& t : summary.runs) {
    if (t.present && DeclaredFound(t)) yaw.push_back(t.yaw_error_deg);
  }
  summary.yaw_error_deg_median = Median(yaw);
  summary.yaw_error_deg_p95 = Quantile(yaw, 0.95);
  return summary;
}

Experiment::Report GreenBoxExperiment::Summarize(const std::vector<TrialOutcome>& outcomes) const {
  const GreenBoxSummary summary = Summary(outcomes);
  // The policy that ran: the scenario's, or the one set_policy gave (a Python callable's name).
  GreenBoxTrialOptions shown = options_;
  if (policy_) shown.policy = policy_->name();
  nlohmann::json json = SummaryJson(summary, shown);
  json["detector"] = judge_ ? judge_->name() : "fusion";
  if (!judge_) json["detector_profile"] = detector::fusion::ProfileName(options_.detector);  // whose sensors it fused
  return {summary.score, FormatSummary(summary, shown), json};
}

}  // namespace seeksim::scenarios
