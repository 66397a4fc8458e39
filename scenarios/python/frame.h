#pragma once
// The Python Frame: an RGB-D frame (a render with its labels, or a sensor frame without them) held
// by a shared pointer, so that NumPy arrays made of its images keep it alive and share its memory.

#include <memory>

#include "sim/rgbd_frame.h"

namespace seeksim::python {

struct Frame {
  std::shared_ptr<const sim::RgbdFrame> frame;
  bool has_labels = false;  // a render's; a sensor frame (an environment's observation, a user's) has none
  static Frame Rendered(sim::RgbdFrame f) { return {std::make_shared<const sim::RgbdFrame>(std::move(f)), true}; }
  // A sensor frame's images are shared (cv::Mat), not copied.
  static Frame Sensor(const sim::SensorFrame& f) {
    sim::RgbdFrame r;
    static_cast<sim::SensorFrame&>(r) = f;
    return {std::make_shared<const sim::RgbdFrame>(std::move(r)), false};
  }
};

}  // namespace seeksim::python
