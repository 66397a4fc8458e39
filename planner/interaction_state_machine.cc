#include "planner/interaction_state_machine.h"

#include <algorithm>
#include <cmath>

#include "sim/check.h"

namespace seeksim::planner {

void InteractionOptions::Validate() const {
  const auto check = [](double value, const char* field, bool positive) {
    SEEKSIM_THROW_UNLESS(std::isfinite(value) && (positive ? value > 0 : value >= 0),
                         "interaction options: " << field << " = " << value << " must be " << (positive ? "> 0" : ">= 0"));
  };
  check(select_s, "select_s", false);
  check(confirm_s, "confirm_s", false);
  check(dwell_s, "dwell_s", false);
  check(max_ray_distance, "max_ray_distance", true);
  check(max_gap_s, "max_gap_s", false);
  check(drag_smoothing_s, "drag_smoothing_s", false);
}

std::string CommandText(const std::string& verb, const std::string& object) { return "<" + verb + " the " + object + ">"; }

InteractionStateMachine::InteractionStateMachine(WorldModel world, InteractionOptions options)
    : world_(std::move(world)), options_(options) {
  options_.Validate();
  world_.Validate();
  world_.table_normal_B.normalize();
}

void InteractionStateMachine::Update(double time_s, const std::optional<PointingRay>& ray) {
  SEEKSIM_THROW_UNLESS(std::isfinite(time_s), "interaction: frame time " << time_s << " is not finite");
  SEEKSIM_THROW_UNLESS(!last_time_s_ || time_s >= *last_time_s_,
                       "interaction: frame time " << time_s << " s is before the previous frame's " << *last_time_s_ << " s");
  last_time_s_ = time_s;
  pointed_ = ray ? SelectObject(*ray, world_.objects, options_.max_ray_distance) : std::nullopt;
  ray_hit_ = ray ? IntersectPlane(*ray, world_.table_point_B, world_.table_normal_B) : std::nullopt;

  switch (state_) {
    case InteractionState::kWaiting: {
      const double dwell_s = TrackPointing(time_s);
      if (candidate_ && dwell_s >= options_.select_s) {
        selected_ = candidate_;
        confirm_from_s_ = time_s;
        Enter(time_s, InteractionState::kSelected);
      }
      break;
    }
    case InteractionState::kSelected:
      TrackPointing(time_s);
      if (candidate_ != selected_) {
        Enter(time_s, InteractionState::kWaiting);
        selected_.reset();
      } else if (time_s - confirm_from_s_ >= options_.confirm_s) {
        Enter(time_s, InteractionState::kConfirmed);
      }
      break;
    case InteractionState::kConfirmed:
      if (ray_hit_) {
        Enter(time_s, InteractionState::kMoving);
        UpdateDrag(time_s);
      }
      break;
    case InteractionState::kMoving:
      UpdateDrag(time_s);
      break;
    case InteractionState::kDone:
      break;
  }
}

double InteractionStateMachine::TrackPointing(double time_s) {
  if (pointed_ && pointed_ == candidate_) {
    candidate_last_s_ = time_s;
  } else if (!candidate_ || time_s - candidate_last_s_ > options_.max_gap_s) {
    // The pointing has left the candidate for longer than a gap: start over on what it points at now.
    candidate_ = pointed_;
    candidate_since_s_ = candidate_last_s_ = time_s;
  }
  return candidate_ ? time_s - candidate_since_s_ : 0.0;
}

void InteractionStateMachine::UpdateDrag(double time_s) {
  if (ray_hit_) recent_hits_.emplace_back(time_s, *ray_hit_);
  while (recent_hits_.size() > 1 && recent_hits_.front().first < time_s - options_.drag_smoothing_s) recent_hits_.pop_front();
  WorldObject& object = world_.objects[*selected_];
  if (!recent_hits_.empty()) {
    // The component-wise median of the window's hits, resting on the tabletop.
    Eigen::Vector3d median;
    for (int k = 0; k < 3; ++k) {
      std::vector<double> values;
      for (const auto& [t, hit] : recent_hits_) values.push_back(hit[k]);
      std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
      median[k] = values[values.size() / 2];
    }
    object.centre_B = median + 0.5 * object.size.z() * world_.table_normal_B;
  }
  const std::optional<int> area = world_.AreaAt(object.centre_B);
  if (area != area_candidate_) {
    area_candidate_ = area;
    area_since_s_ = time_s;
  }
  area_ = area;
  if (area && time_s - area_since_s_ >= options_.dwell_s) {
    command_ = CommandText(world_.areas[*area].verb, object.name);
    command_time_s_ = time_s;
    Enter(time_s, InteractionState::kDone);
  }
}

void InteractionStateMachine::Enter(double time_s, InteractionState to) {
  InteractionTransition t{time_s, state_, to, selected_ ? world_.objects[*selected_].name : "", ""};
  if (to == InteractionState::kDone && area_) t.area = world_.areas[*area_].name;
  transitions_.push_back(t);
  state_ = to;
}

std::vector<int> InteractionStateMachine::visited_states() const {
  std::vector<int> out = {static_cast<int>(InteractionState::kWaiting)};
  for (const InteractionTransition& t : transitions_) out.push_back(static_cast<int>(t.to));
  return out;
}

}  // namespace seeksim::planner
