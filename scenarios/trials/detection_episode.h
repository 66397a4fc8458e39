#pragma once
// One detection trial a view at a time (seed 000's detection from more than one
// view): the trial's draws from its seed (the target there or not, its
// placement, every view's noise and faults), the Baxter's wrist camera and the
// real graph detector, and the scoring against ground truth once it has ended.
// An action is a view drawn near the arm's home view (as a trial's first), a
// view from an eye toward a point, or a stop. After a scored view that found
// nothing, the partial scene graph's next view (planner/next_view.h) is there
// for the caller to take or not. The episode ends when a view finds a target,
// when the views are spent, or at a stop. DetectionExperiment's trials run
// seed 000's own policy through it (DriveSecondLook); the Python environment
// (ActiveViewEnv) lets its agent choose the views instead.

#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <string>

#include "detector/graph/target_detector.h"
#include "planner/next_view.h"
#include "scenarios/experiments/detection_scenario.h"
#include "scenarios/experiments/experiment.h"
#include "scenarios/setup/target_dataset.h"
#include "scenarios/trials/detection_trials.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios {

struct DetectionAction {
  enum class Kind { kHome, kFrom, kStop };
  Kind kind = Kind::kHome;
  Eigen::Vector3d eye_B = Eigen::Vector3d::Zero(), look_B = Eigen::Vector3d::Zero();  // kFrom's view (base frame, m)
  static DetectionAction Home() { return {}; }
  static DetectionAction From(const Eigen::Vector3d& eye, const Eigen::Vector3d& look) { return {Kind::kFrom, eye, look}; }
  static DetectionAction Stop() { return {Kind::kStop, {}, {}}; }
};

// What became of a view: none taken yet, out of the arm's reach or the sensor's range (no view taken),
// lost to an injected fault (a view taken, nothing scored), or detected on and scored.
enum class ViewResult { kNone, kUnreachable, kLost, kScored };
const char* ViewResultName(ViewResult r);

class DetectionEpisode {
 public:
  // Lays trial `index` out from `seed` (then `after_place`, where given). A sim::SimulationError ends
  // the trial at once (error()). The scenario, noise, detector and scene must outlive the episode.
  DetectionEpisode(const DetectionScenario& scenario, const sim::SensorNoiseOptions& noise, const detector::graph::TargetDetector& detector,
                   TargetScene& scene, const std::function<void(TargetScene&)>& after_place, int index, std::uint64_t seed);
  DetectionEpisode(const DetectionEpisode&) = delete;
  DetectionEpisode& operator=(const DetectionEpisode&) = delete;

  int index() const { return trial_.index; }
  // The point the home views aim at (where the placement put the target, or would have).
  const Eigen::Vector3d& home_look() const { return home_look_; }
  int views() const { return trial_.views; }
  int views_left() const { return scenario_.views - trial_.views; }
  // Home views may be drawn this many more times (reachable or not), as a trial's first views are.
  int home_draws_left() const { return 20 * scenario_.views - home_draws_; }
  bool scored_any() const { return scored_any_; }
  // Ended: a view found a target, the views are spent, a stop, no home view reachable before any was
  // scored, or an error.
  bool done() const;
  const std::string& error() const { return trial_.error; }

  // The latest view: what became of it, its eye and look point, and (scored) the detections and, when
  // it found nothing, the scene graph's next view (none where no surface is promising). A lost view
  // leaves the detections and next view of the view before it.
  ViewResult last_result() const { return last_result_; }
  const Eigen::Vector3d& last_eye() const { return last_eye_; }
  const Eigen::Vector3d& last_look() const { return last_look_; }
  const detector::graph::GraphDetections& detections() const { return detections_; }
  const std::optional<planner::NextView>& next_view() const { return next_; }
  // How the next views are planned (the sensor's minimum range among them); a plan lists at most
  // planner::MaxNextViewEyes(next_view_options()) eyes.
  const planner::NextViewOptions& next_view_options() const { return next_view_options_; }
  // The latest view's frame as the sensor gave it (no labels); null before the first view taken.
  const sim::SensorFrame* last_frame() const { return frame_ ? &*frame_ : nullptr; }

  // Takes a view (or stops); throws seeksim::Error when done, or for a home view when none may be drawn.
  // A sim::SimulationError ends the trial with that error.
  ViewResult Act(const DetectionAction& action);
  // A line of the trial's record (why the policy stopped, say).
  void Note(std::string message) { trial_.messages.push_back(std::move(message)); }
  // Once done: the trial scored against ground truth.
  TrialOutcome Finish();

 private:
  ViewResult TakeView(const DetectionAction& action);

  const DetectionScenario& scenario_;
  const sim::SensorNoiseOptions& noise_;
  const detector::graph::TargetDetector& detector_;
  TargetScene& scene_;
  std::chrono::steady_clock::time_point start_;
  std::mt19937_64 rng_;
  DetectionTrial trial_;
  Eigen::Vector3d home_look_ = Eigen::Vector3d::Zero();
  int home_draws_ = 0;
  bool scored_any_ = false, stopped_ = false, finished_ = false;
  ViewResult last_result_ = ViewResult::kNone;
  Eigen::Vector3d last_eye_ = Eigen::Vector3d::Zero(), last_look_ = Eigen::Vector3d::Zero();
  detector::graph::GraphDetections detections_;
  planner::NextViewOptions next_view_options_;
  std::optional<planner::NextView> next_;
  std::optional<sim::SensorFrame> frame_;
};

// Seed 000's policy: home views until one is scored (a lost or unreachable one is drawn again); then,
// while the latest scored view found nothing and its graph points somewhere, that next view from its
// first reachable eye (a lost one: the same plan again); a stop when no planned eye is reachable,
// when the graph points nowhere, or without a second look (`second_look` false).
void DriveSecondLook(DetectionEpisode& episode, bool second_look);

}  // namespace seeksim::scenarios
