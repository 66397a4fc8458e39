#pragma once
// Builders of the constraint kinds, one translation unit each
// (constraint_<kind>.cc); MakeConstraint dispatches on the entry's type.

#include <memory>
#include <string>

#include "detector/graph/constraint.h"

namespace seeksim::detector::graph::internal {

std::unique_ptr<Constraint> MakeSize(const YAML::Node& entry, const std::string& where);
std::unique_ptr<Constraint> MakeOrientation(const YAML::Node& entry, const std::string& where);
std::unique_ptr<Constraint> MakeLocation(const YAML::Node& entry, const std::string& where);
std::unique_ptr<Constraint> MakePairwiseVertical(const YAML::Node& entry, const std::string& where);
std::unique_ptr<Constraint> MakeRectangle(const YAML::Node& entry, const std::string& where);
std::unique_ptr<Constraint> MakeConvexBox(const YAML::Node& entry, const std::string& where);
std::unique_ptr<Constraint> MakeHandArmRelationship(const YAML::Node& entry, const std::string& where);

}  // namespace seeksim::detector::graph::internal
