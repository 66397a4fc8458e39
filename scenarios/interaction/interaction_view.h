#pragma once
// The robot's feedback view of seed 000 section VII.C: the world model and the
// pointing state drawn over the wrist camera's image. Static objects are thin
// grey boxes, tabletop objects white, the object pointed at orange, the selected
// one red (at its virtual position while it is dragged); functional areas are
// cyan footprints on the tabletop with their verb; the ray runs from the
// fingertip (green) to where it meets the tabletop (magenta).

#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "planner/interaction_state_machine.h"
#include "sim/rgbd_frame.h"

namespace seeksim::scenarios {

// "waiting", "selected", "confirmed", "moving", "done".
std::string StateName(planner::InteractionState state);

// A BGR image the size of the frame.
cv::Mat DrawFeedback(const sim::RgbdFrame& frame, const planner::InteractionStateMachine& fsm,
                     const std::optional<planner::PointingRay>& ray, double time_s);

}  // namespace seeksim::scenarios
