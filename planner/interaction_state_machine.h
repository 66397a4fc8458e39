#pragma once
// The interaction flow of seed 000 section VII.D (its Fig. 6), driven by one
// pointing ray per camera frame (or none, when no pointing hand was detected):
//
//   1 waiting    until one object has been pointed at for select_s;
//   2 selected   (the object turns red) until it has been pointed at for confirm_s more,
//                or back to 1 when the pointing leaves it;
//   3 confirmed  the selection is fixed; on the next frame whose ray meets the tabletop:
//   4 moving     the object's virtual position follows where the ray meets the tabletop plane;
//   5 done       once the object has stayed inside one functional area for dwell_s: the command
//                "<verb the object>", e.g. "<heat the mug>".
//
// Times are the frames' simulated times in seconds; they must not decrease. Short gaps in the
// pointing (missed detections, a frame's jitter) up to max_gap_s do not break a selection.

#include <Eigen/Geometry>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "planner/pointing_ray.h"
#include "planner/world_model.h"

namespace seeksim::planner {

enum class InteractionState { kWaiting = 1, kSelected = 2, kConfirmed = 3, kMoving = 4, kDone = 5 };

struct InteractionOptions {
  double select_s = 1.0;           // pointing at one object before it is selected (state 2)
  double confirm_s = 2.0;          // more pointing before the selection is confirmed (state 3)
  double dwell_s = 1.0;            // inside one functional area before the command (state 5)
  double max_ray_distance = 0.12;  // m, from an object's centre to the ray, for it to be pointed at
  double max_gap_s = 0.35;         // pointing may lapse this long without breaking a selection
  double drag_smoothing_s = 0.2;   // the dragged position is the median of this window's ray hits
  // Throws seeksim::Error naming the field when a value is out of range.
  void Validate() const;
};

struct InteractionTransition {
  double time_s = 0;
  InteractionState from = InteractionState::kWaiting, to = InteractionState::kWaiting;
  std::string object;  // the selected object ("" in state 1)
  std::string area;    // the area of a command (state 5)
};

class InteractionStateMachine {
 public:
  // Validates the options and the world model.
  InteractionStateMachine(WorldModel world, InteractionOptions options = {});

  // One frame. Throws when time_s is not finite or is before the previous frame's.
  void Update(double time_s, const std::optional<PointingRay>& ray);

  InteractionState state() const { return state_; }
  // The world model as the interaction has changed it (the dragged object's position).
  const WorldModel& world() const { return world_; }
  // The object being pointed at this frame (the closest to the ray within max_ray_distance).
  std::optional<int> pointed() const { return pointed_; }
  // The selected object (states 2 to 5).
  std::optional<int> selected() const { return selected_; }
  // Where the ray met the tabletop this frame (any state).
  std::optional<Eigen::Vector3d> ray_hit() const { return ray_hit_; }
  // The functional area the dragged object is in (state 4 and 5).
  std::optional<int> area() const { return area_; }
  // The command, once in state 5.
  const std::optional<std::string>& command() const { return command_; }
  std::optional<double> command_time_s() const { return command_time_s_; }
  const std::vector<InteractionTransition>& transitions() const { return transitions_; }
  // The states visited, in order, starting with 1.
  std::vector<int> visited_states() const;

 private:
  void Enter(double time_s, InteractionState to);
  // Tracks which object the pointing dwells on; returns how long it has (0 when none).
  double TrackPointing(double time_s);
  void UpdateDrag(double time_s);

  WorldModel world_;
  InteractionOptions options_;
  InteractionState state_ = InteractionState::kWaiting;
  std::optional<double> last_time_s_;
  std::optional<int> pointed_, selected_, area_;
  std::optional<Eigen::Vector3d> ray_hit_;
  // The object the pointing dwells on, since when, and when it was last pointed at.
  std::optional<int> candidate_;
  double candidate_since_s_ = 0, candidate_last_s_ = 0;
  double confirm_from_s_ = 0;
  std::optional<int> area_candidate_;
  double area_since_s_ = 0;
  std::deque<std::pair<double, Eigen::Vector3d>> recent_hits_;
  std::optional<std::string> command_;
  std::optional<double> command_time_s_;
  std::vector<InteractionTransition> transitions_;
};

// "<verb the object>", e.g. "<heat the mug>".
std::string CommandText(const std::string& verb, const std::string& object);

}  // namespace seeksim::planner
