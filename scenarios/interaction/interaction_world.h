#pragma once
// The interaction's world model (planner::WorldModel) filled for a scenario:
// from ground truth (the named bodies' boxes), or from the project's own
// perception (seed 000 section VII.A), with the person out of sight:
//   - the tabletop plane: the scene graph's largest surface facing up;
//   - the tabletop objects: Euclidean clusters above it, each named after the
//     known object (the object models' sizes) whose size it is closest to;
//   - the microwave: the graph pipeline with the microwave template (its front
//     with a handle), the box behind the front by the scenario's depth;
//   - other large static objects (shelf, fridge): the stored map, i.e. ground truth.
// Every object says where it came from (WorldObject::source).

#include <ostream>
#include <random>

#include "planner/world_model.h"
#include "scenarios/setup/hand_rig.h"
#include "scenarios/experiments/interaction_scenario.h"
#include "sim/arm.h"
#include "sim/renderer.h"
#include "sim/world.h"

namespace seeksim::scenarios {

// Moves the wrist camera (IK from the current joints, then physics) to look from eye_B at look_at_B.
// Throws naming `where` when the view cannot be reached or the arm does not settle.
void LookFrom(sim::Arm& arm, const Eigen::Vector3d& eye_B, const Eigen::Vector3d& look_at_B, const std::string& where);

// Every object the scenario names, from the bodies' boxes; the drag plane is the table's top; the
// areas are the scenario's. Throws naming the scenario file and the object when a body is missing.
planner::WorldModel WorldModelFromTruth(const sim::World& world, const InteractionScenario& scenario);

// Perceives the world from the scenario's perception views and then its camera view (the arm moves
// to each; the hand is hidden and stays hidden). `truth` is the stored map for what is not
// perceived and the object models' sizes for recognition. Throws when no table is seen.
planner::WorldModel WorldModelFromDetection(sim::World& world, sim::Arm& arm, HandRig& rig, sim::Renderer& renderer,
                                            const InteractionScenario& scenario, const planner::WorldModel& truth,
                                            std::mt19937_64& rng, std::ostream& log);

}  // namespace seeksim::scenarios
