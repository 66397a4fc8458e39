#pragma once
// How the ST12's hand camera takes a view of a region in the green-box
// experiments: colour only or RGB-D, image size, the heights it may look down
// from, the sensor model, IK and motion options, refinement views and
// injected faults.
// Lengths in metres.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/arm.h"
#include "sim/fault_injection.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios {

// What reaches the detector: colour only (seed 001's ST-MC33) or colour and depth.
enum class CameraSensor { kColour, kRgbd };
const char* CameraSensorName(CameraSensor sensor);                             // colour | rgbd
CameraSensor ParseCameraSensor(const std::string& name, const std::string& field);  // throws naming field and value

struct ViewOptions {
  CameraSensor sensor = CameraSensor::kColour;
  int width = 640;
  int height = 480;
  double min_height = 0.2;        // m above the floor
  double max_height = 0.9;        // m above the floor
  double border = 0.06;           // m added around a region (half the box length)
  double catch_margin = 0.03;     // m: an object fitted this far outside a region still belongs to it
                                  // (about a far monocular fit's error), so one on an edge is not lost
  double light_scale = 1.0;
  sim::SensorNoiseOptions noise;  // default: perfect sensor
  sim::IkOptions ik;
  sim::MotionOptions motion;
  sim::FaultOptions faults;       // injected faults (luminosity and arm error add to the above)
  std::uint64_t seed = 1;         // sensor noise, fault and pose-error draws
  // A look reads the detector's sensors in the model's learned order and stops once the search's
  // decision is settled (sensor_order.h); false: every sensor on every candidate of the snapshot,
  // read when it is prepared (the detector without an order).
  bool ordered_sensors = true;
};

}  // namespace seeksim::scenarios
