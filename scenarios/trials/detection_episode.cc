#include "scenarios/trials/detection_episode.h"

#include <sstream>

#include "scenarios/trials/target_scoring.h"
#include "sim/check.h"
#include "sim/fault_injection.h"
#include "sim/simulation_error.h"

namespace seeksim::scenarios {

const char* ViewResultName(ViewResult r) {
  switch (r) {
    case ViewResult::kNone: return "none";
    case ViewResult::kUnreachable: return "unreachable";
    case ViewResult::kLost: return "lost";
    case ViewResult::kScored: return "scored";
  }
  return "?";
}

DetectionEpisode::DetectionEpisode(const DetectionScenario& scenario, const sim::SensorNoiseOptions& noise,
                                   const detector::graph::TargetDetector& detector, TargetScene& scene,
                                   const std::function<void(TargetScene&)>& after_place, int index, std::uint64_t seed)
    : scenario_(scenario), noise_(noise), detector_(detector), scene_(scene), start_(std::chrono::steady_clock::now()), rng_(seed) {
  trial_.index = index;
  trial_.seed = seed;
  trial_.present = std::uniform_real_distribution<double>(0, 1)(rng_) >= scenario_.absent_rate;
  next_view_options_.min_range = noise_.min_range;
  try {
    home_look_ = scene_.Place(trial_.present, rng_);
    if (after_place) after_place(scene_);
  } catch (const sim::SimulationError& e) {
    trial_.error = e.what();  // the simulation failed: an outcome of this trial
  }
}

bool DetectionEpisode::done() const {
  return !trial_.error.empty() || stopped_ || views_left() <= 0 || (scored_any_ && trial_.detections > 0) ||
         (!scored_any_ && home_draws_left() <= 0);
}

ViewResult DetectionEpisode::Act(const DetectionAction& action) {
  SEEKSIM_THROW_UNLESS(!done(), scenario_.name << ": detection trial " << trial_.index << " has ended");
  if (action.kind == DetectionAction::Kind::kStop) {
    stopped_ = true;
    return last_result_;
  }
  SEEKSIM_THROW_UNLESS(action.kind != DetectionAction::Kind::kHome || home_draws_left() > 0,
                       scenario_.name << ": detection trial " << trial_.index << ": no home view may be drawn any more ("
                                      << 20 * scenario_.views << " drawn)");
  SEEKSIM_THROW_UNLESS(action.kind != DetectionAction::Kind::kFrom || (action.eye_B.allFinite() && action.look_B.allFinite()),
                       scenario_.name << ": detection trial " << trial_.index << ": a view's eye and look point must be finite");
  try {
    last_result_ = TakeView(action);
  } catch (const sim::SimulationError& e) {
    trial_.error = e.what();
    last_result_ = ViewResult::kNone;
  }
  return last_result_;
}

ViewResult DetectionEpisode::TakeView(const DetectionAction& action) {
  const DetectionScenario& s = scenario_;
  const bool home = action.kind == DetectionAction::Kind::kHome;
  home_draws_ += home;
  const Eigen::Vector3d look = home ? home_look_ : action.look_B;
  std::optional<sim::RgbdFrame> frame = home ? scene_.View(look, rng_, s.width, s.height, s.faults.luminosity, noise_.min_range)
                                             : scene_.ViewFrom(action.eye_B, look, s.width, s.height, s.faults.luminosity, noise_.min_range);
  // The arm cannot reach this view, or it is too close for the sensor: no view taken.
  if (!frame) return ViewResult::kUnreachable;
  ++trial_.views;
  last_eye_ = frame->X_BC.translation();
  last_look_ = look;
  if (!home) {
    std::ostringstream m;
    const Eigen::Vector3d& e = action.eye_B;
    if (next_ && (next_->look_B - look).norm() < 1e-9) {
      m << "second look at surface " << next_->surface << " (" << next_->score << " of node " << next_->template_node
        << "'s constraints) from (" << e.x() << ", " << e.y() << ", " << e.z() << ")";
    } else {
      m << "view from (" << e.x() << ", " << e.y() << ", " << e.z() << ") toward (" << look.x() << ", " << look.y() << ", " << look.z() << ")";
    }
    trial_.messages.push_back(m.str());
  }
  sim::ApplySensorNoise(noise_, rng_, *frame);
  sim::ApplyFrameFaults(s.faults, rng_, *frame);
  auto lost = [&](const std::string& why) {
    ++trial_.lost_views;
    if (!home && !trial_.messages.empty()) trial_.messages.back() += ": lost";
    trial_.messages.push_back(why);
    return ViewResult::kLost;
  };
  if (sim::DrawDroppedFrame(s.faults, rng_)) {
    frame_.reset();
    return lost("frame lost (injected fault)");
  }
  frame_ = static_cast<const sim::SensorFrame&>(*frame);  // the detector's view: no labels
  const detector::graph::SegmentationOptions segmentation;
  detector::graph::GraphDetections found;
  std::optional<planner::NextView> next;
  TargetTruth truth;
  try {
    sim::MaybeThrowDetectorFault(s.faults, rng_);
    const detector::graph::SceneGraph graph = detector::graph::SceneGraph::Build(*frame, segmentation);
    found = detector_.Detect(graph);
    // Nothing found: the partial graph says where to look next (the detector's view, no ground truth).
    if (found.count() == 0) next = planner::PlanNextView(detector_.target(), graph, last_eye_, next_view_options_);
    truth = scene_.Truth(&graph, *frame, graph.grid_step());  // scoring only
  } catch (const sim::InjectedFault& e) {
    return lost(std::string("detector failed: ") + e.what());
  }
  detections_ = found;
  next_ = next;
  scored_any_ = true;
  TargetScore score;
  ScoreFrame(found, truth, score);
  ++trial_.looks;
  trial_.detections = static_cast<int>(found.count());
  if (trial_.detections > 0 && trial_.views_to_detect == 0) trial_.views_to_detect = trial_.views;
  trial_.success = trial_.present ? score.tp == 1 : trial_.detections == 0;
  trial_.error_mm.reset();
  if (score.tp == 1 && !score.position_mm.empty()) trial_.error_mm = score.position_mm.front();
  trial_.false_positives = score.fp;
  trial_.missed = score.fn;
  return ViewResult::kScored;
}

TrialOutcome DetectionEpisode::Finish() {
  SEEKSIM_THROW_UNLESS(done(), scenario_.name << ": detection trial " << trial_.index << ": Finish before it has ended");
  SEEKSIM_THROW_UNLESS(!finished_, scenario_.name << ": detection trial " << trial_.index << ": finished twice");
  finished_ = true;
  if (trial_.error.empty() && !scored_any_) {
    if (trial_.views == 0 && !stopped_) {
      trial_.error = "no view of the target was reachable beyond the sensor's minimum range";
    } else {
      // Nothing was scored (every view lost, or a stop before any view): nothing was declared, a miss
      // where the target was there.
      trial_.success = !trial_.present;
      trial_.missed = trial_.present ? 1 : 0;
      trial_.messages.push_back(trial_.views == 0 ? "stopped before any view" : "every view was lost");
    }
  }
  trial_.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  TrialOutcome outcome = DetectionOutcome(trial_);
  outcome.record = trial_;
  return outcome;
}

void DriveSecondLook(DetectionEpisode& e, bool second_look) {
  while (!e.done()) {
    if (!e.scored_any()) {
      e.Act(DetectionAction::Home());
      continue;
    }
    if (!second_look || !e.next_view()) {
      e.Act(DetectionAction::Stop());
      break;
    }
    const planner::NextView plan = *e.next_view();
    bool taken = false;
    for (const Eigen::Vector3d& eye : plan.eyes_B) {
      if (e.Act(DetectionAction::From(eye, plan.look_B)) == ViewResult::kUnreachable) continue;
      taken = true;  // lost: its plan stays the next view, tried again from its first reachable eye
      break;
    }
    if (!taken && !e.done()) {
      e.Note("no planned next view was reachable");
      e.Act(DetectionAction::Stop());
    }
  }
}

}  // namespace seeksim::scenarios
