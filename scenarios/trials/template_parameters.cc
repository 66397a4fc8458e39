#include "scenarios/trials/template_parameters.h"

#include <cstdlib>

#include "sim/check.h"

namespace seeksim::scenarios {

void SetTemplateParameter(YAML::Node& root, const std::string& name, double value) {
  const size_t a = name.find('.'), b = name.find('.', a + 1);
  SEEKSIM_THROW_UNLESS(a != std::string::npos && b != std::string::npos,
                       "--param " << name << ": a constraint threshold is NODE.TYPE.FIELD or NODE.TYPE.FIELD[i]");
  const std::string node = name.substr(0, a), type = name.substr(a + 1, b - a - 1);
  std::string field = name.substr(b + 1);
  int index = -1;
  if (const size_t br = field.find('['); br != std::string::npos) {
    index = std::atoi(field.c_str() + br + 1);
    field = field.substr(0, br);
  }
  YAML::Node constraints;
  if (node.find('-') == std::string::npos) {
    SEEKSIM_THROW_UNLESS(root["nodes"] && root["nodes"][node], "--param " << name << ": the template has no node '" << node << "'");
    constraints = root["nodes"][node]["constraints"];
  } else {
    const std::string first = node.substr(0, node.find('-')), second = node.substr(node.find('-') + 1);
    for (YAML::Node edge : root["edges"]) {
      if (edge["nodes"][0].as<std::string>() == first && edge["nodes"][1].as<std::string>() == second) constraints = edge["constraints"];
    }
    SEEKSIM_THROW_UNLESS(constraints, "--param " << name << ": the template has no edge " << first << "-" << second);
  }
  for (YAML::Node c : constraints) {
    if (c["type"].as<std::string>() != type) continue;
    SEEKSIM_THROW_UNLESS(c[field], "--param " << name << ": constraint " << type << " of " << node << " has no field '" << field << "'");
    if (index < 0) {
      SEEKSIM_THROW_UNLESS(c[field].IsScalar(), "--param " << name << ": field '" << field << "' is a list; name an element [i]");
      c[field] = value;
    } else {
      SEEKSIM_THROW_UNLESS(c[field].IsSequence() && index < static_cast<int>(c[field].size()),
                           "--param " << name << ": field '" << field << "' has no element " << index);
      c[field][index] = value;
    }
    return;
  }
  SEEKSIM_THROW("--param " << name << ": node " << node << " has no " << type << " constraint");
}

}  // namespace seeksim::scenarios
