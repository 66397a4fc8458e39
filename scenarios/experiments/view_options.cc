#include "scenarios/experiments/view_options.h"

#include "sim/check.h"

namespace seeksim::scenarios {

const char* CameraSensorName(CameraSensor sensor) { return sensor == CameraSensor::kColour ? "colour" : "rgbd"; }

CameraSensor ParseCameraSensor(const std::string& name, const std::string& field) {
  if (name == "colour") return CameraSensor::kColour;
  if (name == "rgbd") return CameraSensor::kRgbd;
  SEEKSIM_THROW(field << " = '" << name << "' must be colour or rgbd");
}

}  // namespace seeksim::scenarios
