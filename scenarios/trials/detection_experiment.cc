#include "scenarios/trials/detection_experiment.h"

#include <sstream>

#include "detector/graph/template_graph.h"
#include "scenarios/experiments/derived_seed.h"
#include "scenarios/trials/template_parameters.h"
#include "sim/check.h"
#include "sim/files.h"

namespace seeksim::scenarios {

DetectionExperiment::DetectionExperiment(DetectionScenario scenario) : scenario_(std::move(scenario)) {
  DetectionScenarioSchema().Validate(scenario_, scenario_.name);
  scenario_.faults.Validate(scenario_.name + ": faults");
  noise_ = sim::SensorNoiseOptions::FromName(scenario_.noise);
}

std::unique_ptr<DetectionExperiment> DetectionExperiment::Load(const std::string& name_or_path, const ExperimentOverrides& v) {
  DetectionScenario d = LoadDetectionScenario(name_or_path);
  ApplyOverrides(v, {SettingsTarget(DetectionScenarioSchema(), d)}, {"--noise"}, d.name, "detection");
  if (v.noise) d.noise = *v.noise;
  return std::make_unique<DetectionExperiment>(std::move(d));
}

std::string DetectionExperiment::TemplateYaml() const {
  const std::string& file = scenario_.template_file;
  YAML::Node root = YAML::Load(sim::ReadTextFile(detector::graph::TemplatePath(file.empty() ? scenario_.target : file)));
  for (const ParameterValue& p : template_point_) SetTemplateParameter(root, p.name, p.value);
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

std::string DetectionExperiment::CheckParameter(const std::string& name) const {
  DetectionExperiment probe(scenario_);
  probe.template_point_ = {{name, 0.0}};
  probe.TemplateYaml();  // throws naming the parameter when the template has no such threshold
  return name;
}

std::unique_ptr<Experiment> DetectionExperiment::At(const std::vector<ParameterValue>& point) const {
  auto copy = std::make_unique<DetectionExperiment>(scenario_);
  copy->template_point_ = template_point_;
  copy->template_point_.insert(copy->template_point_.end(), point.begin(), point.end());
  std::ostringstream where;
  for (const ParameterValue& p : point) where << (where.tellp() > 0 ? " " : "") << p.name << "=" << p.value;
  detector::graph::TargetTemplates::Parse(copy->TemplateYaml(), where.str());  // thresholds it rejects: not a valid point
  return copy;
}

void DetectionExperiment::Prepare() {
  if (scene_) return;
  const std::string templates = scenario_.template_file.empty() ? scenario_.target : scenario_.template_file;
  if (template_point_.empty()) {
    detector_ = std::make_unique<detector::graph::TargetDetector>(detector::graph::TargetDetector::Load(templates, scenario_.order_file));
  } else {
    detector::graph::TargetTemplates target = detector::graph::TargetTemplates::Parse(TemplateYaml(), templates + " (tuned)");
    std::vector<int> order = scenario_.order_file.empty() ? detector::graph::FileOrder(target)
                                                          : detector::graph::LoadOrder(scenario_.order_file, target).order;
    detector_ = std::make_unique<detector::graph::TargetDetector>(std::move(target), std::move(order));
  }
  scene_ = std::make_unique<TargetScene>(scenario_.target);
}

std::unique_ptr<DetectionEpisode> DetectionExperiment::BeginTrial(int index) {
  SEEKSIM_THROW_UNLESS(index >= 0 && index < trials(), name() << ": trial " << index << " is not one of its " << trials() << " trials");
  Prepare();
  return std::make_unique<DetectionEpisode>(scenario_, noise_, *detector_, *scene_, after_place_, index, DerivedSeed(seed(), index));
}

TrialOutcome DetectionExperiment::DoRunTrial(int index, std::uint64_t seed) {
  Prepare();
  DetectionEpisode episode(scenario_, noise_, *detector_, *scene_, after_place_, index, seed);
  DriveSecondLook(episode, scenario_.second_look);
  return episode.Finish();
}

DetectionTrial DetectionExperiment::RunDetectionTrial(int index) {
  return RecordOf<DetectionTrial>(RunTrial(index), name());
}

DetectionSummary DetectionExperiment::Summary(const std::vector<TrialOutcome>& outcomes) const {
  DetectionSummary summary;
  for (const TrialOutcome& outcome : outcomes) {
    summary.runs.push_back(RecordOf<DetectionTrial>(outcome, name()));
  }
  summary.score = ScoreTrials(scenario_.name, kind(), scenario_.seed, outcomes);
  return summary;
}

Experiment::Report DetectionExperiment::Summarize(const std::vector<TrialOutcome>& outcomes) const {
  const DetectionSummary summary = Summary(outcomes);
  return {summary.score, FormatDetectionSummary(summary, scenario_), DetectionSummaryJson(summary, scenario_)};
}

}  // namespace seeksim::scenarios

