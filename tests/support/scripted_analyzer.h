#pragma once
// The planner tests' analyzer, a scripted world for the search: no arm, renderer or detector.

#include <optional>
#include <string>
#include <vector>

#include "planner/region_analyzer.h"

namespace seeksim::planner {

// A scripted analyzer: the object is at `target` (or nowhere); a region that
// contains it gives evidence of likelihood ratio 4 (20 at depth 3 and deeper),
// any other 0.05.
class ScriptedAnalyzer final : public RegionAnalyzer {
 public:
  explicit ScriptedAnalyzer(std::optional<Eigen::Vector2d> target) : target_(target) {}
  std::string name() const override { return "scripted"; }
  std::vector<Region> looked;
  std::vector<std::vector<Region>> approaches;  // what each Refine was asked to frame
  std::vector<detector::fusion::Evidence> approach_evidence;  // what each approach's views say (then nothing)
  std::vector<detector::fusion::Settle> settles;              // what each look was told it decides
  int child_requests = 0;
  static double Ratio(bool hit, int depth) { return !hit ? 0.05 : depth >= 3 ? 20.0 : 4.0; }

 protected:
  RegionAnalysis DoAnalyze(const Region& region, const detector::fusion::Settle& settle) override {
    looked.push_back(region);
    settles.push_back(settle);
    RegionAnalysis a;
    a.captured = true;
    a.time_s = 1.0;
    a.evidence = Score(region);
    if (target_ && region.Contains(*target_)) {
      detector::fusion::BoxEstimate e;
      e.centre_B = Eigen::Vector3d(target_->x(), target_->y(), 0.025);
      a.location = e;
    }
    return a;
  }
  std::vector<detector::fusion::Evidence> DoChildEvidence(const std::vector<Region>& children) override {
    std::vector<detector::fusion::Evidence> evidence;
    for (const Region& c : children) evidence.push_back(Score(c));
    child_requests += 1;
    return evidence;
  }
  Refinement DoRefine(const detector::fusion::BoxEstimate& estimate, const std::vector<Region>& approach, int,
                      const detector::fusion::Settle&) override {
    approaches.push_back(approach);
    const size_t k = approaches.size() - 1;
    return {estimate, k < approach_evidence.size() ? approach_evidence[k] : detector::fusion::Evidence{}, 0};
  }

 private:
  detector::fusion::Evidence Score(const Region& r) const {
    return {Ratio(target_ && r.Contains(*target_), r.depth), 1.0};
  }
  std::optional<Eigen::Vector2d> target_;
};

}  // namespace seeksim::planner
