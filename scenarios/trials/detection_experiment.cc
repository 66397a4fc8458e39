#include "scenarios/trials/detection_experiment.h"

#include <chrono>
#include <random>
#include <sstream>

#include "detector/graph/template_graph.h"
#include "planner/next_view.h"
#include "scenarios/experiments/derived_seed.h"
#include "scenarios/trials/target_scoring.h"
#include "scenarios/trials/template_parameters.h"
#include "sim/check.h"
#include "sim/fault_injection.h"
#include "sim/files.h"
#include "sim/sensor_noise.h"
#include "sim/simulation_error.h"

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

DetectionExperiment::ViewOutcome DetectionExperiment::TakeView(DetectionTrial& t, const Eigen::Vector3d* eye,
                                                               const Eigen::Vector3d& look, std::mt19937_64& rng,
                                                               std::optional<planner::NextView>& next) {
  const DetectionScenario& s = scenario_;
  std::optional<sim::RgbdFrame> frame = eye ? scene_->ViewFrom(*eye, look, s.width, s.height, s.faults.luminosity, noise_.min_range)
                                            : scene_->View(look, rng, s.width, s.height, s.faults.luminosity, noise_.min_range);
  // The arm cannot reach this view, or it is too close for the sensor: the caller draws or plans another.
  if (!frame) return ViewOutcome::kUnreachable;
  ++t.views;
  sim::ApplySensorNoise(noise_, rng, *frame);
  sim::ApplyFrameFaults(s.faults, rng, *frame);
  if (sim::DrawDroppedFrame(s.faults, rng)) {
    ++t.lost_views;
    t.messages.push_back("frame lost (injected fault)");
    return ViewOutcome::kLost;
  }
  const detector::graph::SegmentationOptions segmentation;
  detector::graph::GraphDetections found;
  TargetTruth truth;
  try {
    sim::MaybeThrowDetectorFault(s.faults, rng);
    const detector::graph::SceneGraph graph = detector::graph::SceneGraph::Build(*frame, segmentation);
    found = detector_->Detect(graph);
    // Nothing found: the partial graph says where to look next (the detector's view, no ground truth).
    next.reset();
    if (found.count() == 0 && s.second_look) {
      planner::NextViewOptions plan;
      plan.min_range = noise_.min_range;
      next = planner::PlanNextView(detector_->target(), graph, frame->X_BC.translation(), plan);
    }
    truth = scene_->Truth(&graph, *frame, graph.grid_step());  // scoring only
  } catch (const sim::InjectedFault& e) {
    ++t.lost_views;
    t.messages.push_back(std::string("detector failed: ") + e.what());
    return ViewOutcome::kLost;
  }
  TargetScore score;
  ScoreFrame(found, truth, score);
  ++t.looks;
  t.detections = static_cast<int>(found.count());
  if (t.detections > 0 && t.views_to_detect == 0) t.views_to_detect = t.views;
  t.success = t.present ? score.tp == 1 : t.detections == 0;
  t.error_mm.reset();
  if (score.tp == 1 && !score.position_mm.empty()) t.error_mm = score.position_mm.front();
  t.false_positives = score.fp;
  t.missed = score.fn;
  return ViewOutcome::kScored;
}

TrialOutcome DetectionExperiment::DoRunTrial(int index, std::uint64_t seed) {
  Prepare();
  const auto t0 = std::chrono::steady_clock::now();
  DetectionTrial t;
  t.index = index;
  t.seed = seed;
  std::mt19937_64 rng(t.seed);
  t.present = std::uniform_real_distribution<double>(0, 1)(rng) >= scenario_.absent_rate;
  try {
    const Eigen::Vector3d first_look = scene_->Place(t.present, rng);
    if (after_place_) after_place_(*scene_);
    // Views near the arm's home view until one is scored (lost ones are retried); then, while nothing
    // is found and views remain, the planned next views: the first reachable eye of each plan.
    std::optional<planner::NextView> next;
    bool scored = false;
    for (int attempt = 0; !scored && attempt < 20 * scenario_.views && t.views < scenario_.views; ++attempt) {
      scored = TakeView(t, nullptr, first_look, rng, next) == ViewOutcome::kScored;
    }
    while (scored && next && t.views < scenario_.views) {
      const planner::NextView plan = *next;
      bool taken = false;
      for (const Eigen::Vector3d& eye : plan.eyes_B) {
        const ViewOutcome v = TakeView(t, &eye, plan.look_B, rng, next);
        if (v == ViewOutcome::kUnreachable) continue;
        taken = true;
        std::ostringstream m;
        m << "second look at surface " << plan.surface << " (" << plan.score << " of node " << plan.template_node
          << "'s constraints) from (" << eye.x() << ", " << eye.y() << ", " << eye.z() << ")"
          << (v == ViewOutcome::kLost ? ": lost" : "");
        t.messages.push_back(m.str());
        if (v == ViewOutcome::kLost) next = plan;  // lost: the same plan again, from its first reachable eye
        break;
      }
      if (!taken) {
        t.messages.push_back("no planned next view was reachable");
        break;
      }
    }
    if (!scored && t.views == 0) {
      t.error = "no view of the target was reachable beyond the sensor's minimum range";
    } else if (!scored) {
      // Every view was lost to injected faults: nothing was declared, a miss where the target was there.
      t.success = !t.present;
      t.missed = t.present ? 1 : 0;
      t.messages.push_back("every view was lost");
    }
  } catch (const sim::SimulationError& e) {
    t.error = e.what();  // the simulation failed: an outcome of this trial
  }
  t.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  TrialOutcome outcome = DetectionOutcome(t);
  outcome.record = std::move(t);
  return outcome;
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

