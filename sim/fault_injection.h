#pragma once
// Faults injected into the closed loop (hardening): each is a scenario
// parameter, and `seeksim robustness` sweeps one over levels. Frame faults act
// on a rendered frame after the sensor model; the others are applied by the
// loops that capture and detect (a lost frame, a detector that throws), which
// record them as a failed view, never as a crash.
//
//   depth_dropout       fraction of the valid depth pixels dropped            [0, 1]
//   depth_noise_scale   extra axial depth noise, in units of the Xtion's
//                       sigma(z) (1 = one more Xtion's worth)                 [0, 100]
//   colour_noise        extra Gaussian colour noise, 8-bit units              [0, 128]
//   luminosity          multiplies every light (down to a tenth)              [0.1, 4]
//   arm_position_mm     error of the arm's reported camera pose, per axis     [0, 200]
//   arm_angle_deg       ... and of its angle, per axis                        [0, 30]
//   dropped_frame       probability a captured frame is lost                  [0, 1]
//   detector_exception  probability the detector throws on a frame            [0, 1]

#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/rgbd_frame.h"

namespace seeksim::sim {

// What an injected fault throws. Only this is counted as a lost view; any other exception in a
// detector or planner is a bug or a bad input, and ends its trial as an error.
class InjectedFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FaultOptions {
  double depth_dropout = 0;
  double depth_noise_scale = 0;
  double colour_noise = 0;
  double luminosity = 1;
  double arm_position_mm = 0;
  double arm_angle_deg = 0;
  double dropped_frame = 0;
  double detector_exception = 0;

  // The names above, in that order.
  static const std::vector<std::string>& Names();
  // Sets the fault `name` to `value`; throws on an unknown name (listing the known ones) or a value
  // outside its range, naming `where`.
  void Set(const std::string& name, double value, const std::string& where = "fault");
  double Get(const std::string& name) const;
  // Throws naming the first fault outside its range.
  void Validate(const std::string& where = "fault") const;
  bool frame_faults() const { return depth_dropout > 0 || depth_noise_scale > 0 || colour_noise > 0; }
};

// Applies the frame faults in place (depth dropout, extra depth noise, colour noise).
void ApplyFrameFaults(const FaultOptions& faults, std::mt19937_64& rng, SensorFrame& frame);

// One draw each: whether this frame is lost, whether the detector throws on it.
bool DrawDroppedFrame(const FaultOptions& faults, std::mt19937_64& rng);
// Throws InjectedFault("injected detector exception") with the fault's probability.
void MaybeThrowDetectorFault(const FaultOptions& faults, std::mt19937_64& rng);

}  // namespace seeksim::sim
