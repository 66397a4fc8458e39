#pragma once
// A detector for the closed loop other than seed 001's fusion detector: what it
// says of one floor region seen in a snapshot. ArmRegionAnalyzer asks it in
// place of the fusion detector when one is set (a user's detector, a Python
// callable, drives the same search, trials and scoring). It is given the frame
// as the sensor gave it, with the pose the arm reports (never the true one),
// and the region; it gives the likelihoods of what it saw and, where it saw
// the object, where the object is.

#include <optional>
#include <string>

#include "detector/fusion/evidence.h"
#include "planner/region.h"
#include "sim/rgbd_frame.h"

namespace seeksim::scenarios {

struct RegionVerdict {
  detector::fusion::Evidence evidence;                    // p(what was seen | present), p(... | absent)
  std::optional<detector::fusion::BoxEstimate> location;  // the object's centre (base frame), when seen
};

class RegionJudge {
 public:
  virtual ~RegionJudge() = default;
  virtual std::string name() const = 0;
  // `frame`'s X_BC is the pose the arm reports. Throws seeksim::Error on a verdict that is not one
  // (negative or non-finite likelihoods, a non-finite location).
  virtual RegionVerdict Judge(const sim::SensorFrame& frame, const planner::Region& region) = 0;
};

}  // namespace seeksim::scenarios
