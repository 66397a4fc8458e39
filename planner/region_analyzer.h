#pragma once
// What the search asks of the world: look at a region (move the camera so it
// frames it, take a snapshot) and say how probable the object is there; then,
// where the search splits the region, in each of its sub-regions, seen in
// that same image. The analyzer gives evidence (the likelihoods of what it
// saw), not posteriors: the search owns the priors (Eq. 5's p(O) per region).
// The search tells the analyzer what it will decide from a look (the
// region's prior and the cuts: detector::fusion::Settle), so that an analyzer
// that reads its sensors in order may stop once the decision is settled
// (sensor_order.h). The closed loop implements it with the arm, renderer and
// fusion detector; tests with a scripted double.

#include <optional>
#include <string>
#include <vector>

#include "detector/fusion/evidence.h"
#include "planner/region.h"

namespace seeksim::planner {

struct RegionAnalysis {
  bool captured = false;       // false: the view was unreachable or the frame was lost
  bool lost = false;           // not captured although the camera got there: the frame was lost or
                               // the detector failed on it (worth another look)
  std::string message;         // why not captured
  detector::fusion::Evidence evidence;                     // for the region itself
  std::optional<detector::fusion::SensorScores> scores;    // what the evidence was made of (for the record)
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
  RegionAnalysis Analyze(const Region& region, const detector::fusion::Settle& settle = {}) {
    return DoAnalyze(region, settle);
  }
  // The evidence for each of `children` in the image of the latest Analyze (an approach's views are
  // not looks), in their order; empty where that look captured nothing.
  std::vector<detector::fusion::Evidence> ChildEvidence(const std::vector<Region>& children) {
    return DoChildEvidence(children);
  }
  // After a FOUND: approach the estimate through `approach` (regions about it, each framed in turn,
  // closer each time), refine it and say what the closer views saw there, in at most `max_snapshots`
  // snapshots (the search's budget left). `settle`: what the search decides from the approach's
  // evidence (the FOUND posterior as prior, and the cuts), so that the last view may stop reading once
  // that is settled.
  Refinement Refine(const detector::fusion::BoxEstimate& estimate, const std::vector<Region>& approach, int max_snapshots,
                    const detector::fusion::Settle& settle = {}) {
    return max_snapshots > 0 ? DoRefine(estimate, approach, max_snapshots, settle) : Refinement{estimate, {}, 0};
  }
  virtual std::string name() const = 0;

 protected:
  virtual RegionAnalysis DoAnalyze(const Region& region, const detector::fusion::Settle& settle) = 0;
  virtual std::vector<detector::fusion::Evidence> DoChildEvidence(const std::vector<Region>& children) = 0;
  virtual Refinement DoRefine(const detector::fusion::BoxEstimate& estimate, const std::vector<Region>& /*approach*/,
                              int /*max_snapshots*/, const detector::fusion::Settle& /*settle*/) {
    return {estimate, {}, 0};
  }
};

}  // namespace seeksim::planner
