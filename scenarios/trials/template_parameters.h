#pragma once
// The constraint thresholds of a target's template graph as tuning parameters:
// NODE.TYPE.FIELD or NODE.TYPE.FIELD[i] (an edge's NODE is "a-b"), e.g.
// top.orientation.max_angle_deg or front.size.width[0].

#include <yaml-cpp/yaml.h>

#include <string>

namespace seeksim::scenarios {

// Sets the parameter `name` of the template `root`; throws naming the parameter when the node, the
// constraint or the field is not in the template.
void SetTemplateParameter(YAML::Node& root, const std::string& name, double value);

}  // namespace seeksim::scenarios
