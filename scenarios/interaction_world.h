#pragma once
// The interaction's world model (planner::WorldModel) filled for a scenario:
// from ground truth (the named bodies' boxes), or from the project's own
// perception of the robot's first frame (the tabletop plane, the objects on it).

#include <ostream>

#include "planner/world_model.h"
#include "scenarios/interaction_scenario.h"
#include "sim/world.h"

namespace seeksim::scenarios {

// Every object the scenario names, from the bodies' boxes; the drag plane is the table's top; the
// areas are the scenario's. Throws naming the scenario file and the object when a body is missing.
planner::WorldModel WorldModelFromTruth(const sim::World& world, const InteractionScenario& scenario);

}  // namespace seeksim::scenarios
