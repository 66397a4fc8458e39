#pragma once
// A detection trial played a view at a time from Python (Scenario.begin_trial on a detection scenario),
// which ActiveViewEnv steps.

#include "scenarios/python/trial_handle.h"
#include "scenarios/trials/detection_episode.h"

namespace seeksim::python {

using DetectionTrialHandle = TrialHandle<scenarios::DetectionEpisode>;

}  // namespace seeksim::python
