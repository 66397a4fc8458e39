#pragma once
// What the search asks of the world: look at a region (move the camera so it
// frames it, take a snapshot) and say how probable the object is there and
// in each of the given sub-regions, seen in that same image. The analyzer
// gives evidence (the likelihoods of what it saw), not posteriors: the search
// owns the priors (Eq. 5's p(O) per region). The closed loop
// implements it with the arm, renderer and fusion detector; tests with a
// scripted double.

#include <optional>
#include <string>
#include <vector>

#include "detector/fusion/fusion_detector.h"
#include "planner/region.h"

namespace seeksim::planner {

struct RegionAnalysis {
  bool captured = false;       // false: the view was unreachable or the frame was lost
  bool lost = false;           // not captured although the camera got there: the frame was lost or
                               // the detector failed on it (worth another look)
  std::string message;         // why not captured
  detector::fusion::Evidence evidence;                     // for the region itself
  std::optional<detector::fusion::SensorScores> scores;    // what the evidence was made of (for the record)
  std::vector<detector::fusion::Evidence> child_evidence;  // one per requested child, from the same image
  std::optional<detector::fusion::BoxEstimate> location;
  double time_s = 0;           // simulated time spent (motion + capture)
  double travel_m = 0;         // camera path length
};

// What approaching a FOUND estimate gave: the refined estimate, the evidence of the approach views
// about the object at the estimate (the search's second look), and the snapshots taken.
struct Refinement {
  std::optional<detector::fusion::BoxEstimate> estimate;
  detector::fusion::Evidence evidence;
  int snapshots = 0;
  double time_s = 0;    // simulated time spent on the approach
  double travel_m = 0;  // camera path length of the approach
};

class RegionAnalyzer {
 public:
  virtual ~RegionAnalyzer() = default;
  RegionAnalysis Analyze(const Region& region, const std::vector<Region>& children) {
    return DoAnalyze(region, children);
  }
  // After a FOUND: approach the estimate through `approach` (regions about it, each framed in turn,
  // closer each time), refine it and say what the closer views saw there, in at most `max_snapshots`
  // snapshots (the search's budget left).
  Refinement Refine(const detector::fusion::BoxEstimate& estimate, const std::vector<Region>& approach, int max_snapshots) {
    return max_snapshots > 0 ? DoRefine(estimate, approach, max_snapshots) : Refinement{estimate, {}, 0};
  }
  virtual std::string name() const = 0;

 protected:
  virtual RegionAnalysis DoAnalyze(const Region& region, const std::vector<Region>& children) = 0;
  virtual Refinement DoRefine(const detector::fusion::BoxEstimate& estimate, const std::vector<Region>& /*approach*/,
                              int /*max_snapshots*/) {
    return {estimate, {}, 0};
  }
};

}  // namespace seeksim::planner
