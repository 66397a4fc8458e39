// MakeConstraint: the factory of the constraint kinds (seed 000 Tables I and II).

#include "detector/graph/constraint.h"
#include "detector/graph/constraint_kinds.h"
#include "detector/graph/hand_shape.h"
#include "detector/graph/has_handle.h"
#include "sim/check.h"

namespace seeksim::detector::graph {

std::unique_ptr<Constraint> MakeConstraint(const YAML::Node& entry, const std::string& where) {
  SEEKSIM_THROW_UNLESS(entry.IsMap(), where << ": a constraint must be a map with a 'type'");
  SEEKSIM_THROW_UNLESS(entry["type"], where << ": field 'type' is missing");
  const std::string type = entry["type"].as<std::string>();
  if (type == "size") return internal::MakeSize(entry, where);
  if (type == "orientation") return internal::MakeOrientation(entry, where);
  if (type == "location") return internal::MakeLocation(entry, where);
  if (type == "has_handle") return std::make_unique<HasHandleConstraint>(entry, where);
  if (type == "rectangle") return internal::MakeRectangle(entry, where);
  if (type == "pairwise_vertical") return internal::MakePairwiseVertical(entry, where);
  if (type == "convex_box") return internal::MakeConvexBox(entry, where);
  if (type == "hand_shape") return std::make_unique<HandShapeConstraint>(entry, where);
  if (type == "hand_arm_relationship") return internal::MakeHandArmRelationship(entry, where);
  SEEKSIM_THROW(where << ": field 'type' = '" << type
                      << "' is not a constraint (size, orientation, location, rectangle, has_handle, hand_shape, pairwise_vertical, convex_box, hand_arm_relationship)");
}

}  // namespace seeksim::detector::graph
