#pragma once
// A green-box trial as JSON (OUT/trial_NNNN.json of seeksim run) and back, for
// the report: presence, truth, layout, status, snapshots, success, error, the
// regions looked at and the estimate.

#include <nlohmann/json.hpp>
#include <string>

#include "scenarios/trials/green_box_trials.h"

namespace seeksim::scenarios {

nlohmann::json TrialJson(const GreenBoxTrial& trial);
// Back from TrialJson. Throws naming `source` on a missing field.
GreenBoxTrial TrialFromJson(const nlohmann::json& json, const std::string& source);

}  // namespace seeksim::scenarios
