#pragma once
// The closed-loop RegionAnalyzer: for each region, a camera pose above its
// centre looking straight down from the height at which the region (plus
// half a box) fills the image as the arm's IK (free roll) turns it: the
// region's extents along the image's axes against the two fields of view;
// the arm's IK and physics take the camera there; the frame is rendered with the sensor
// model and scored by the fusion detector with the pose the arm reports and
// the accuracy it states.

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>

#include "detector/fusion/fusion_detector.h"
#include "planner/region_analyzer.h"
#include "scenarios/experiments/view_options.h"
#include "scenarios/trials/region_judge.h"
#include "sim/arm.h"
#include "sim/renderer.h"

namespace seeksim::scenarios {

using planner::Region;
using planner::RegionAnalysis;
using planner::RegionAnalyzer;


class ArmRegionAnalyzer final : public RegionAnalyzer {
 public:
  // `detector` may be null only when a judge (set_judge) judges every look instead.
  ArmRegionAnalyzer(sim::World& world, sim::Arm& arm, sim::Renderer& renderer,
                    const detector::fusion::FusionDetector* detector, double floor_z, ViewOptions options);
  std::string name() const override { return "arm+fusion"; }

  // The camera pose (optical frame) that frames `region`, before IK.
  Eigen::Isometry3d ViewPose(const Eigen::Vector2d& centre, double height_above_floor) const;
  // The first guess, before the roll is known: the vertical field of view holds the region's longer side.
  double ViewHeight(const Region& region) const;
  // The height at which `region` plus the border fits the image of a camera turned as X_BC is.
  double FramingHeight(const Region& region, const Eigen::Isometry3d& X_BC) const;
  int snapshots() const { return snapshots_; }
  // The detector's time so far (preparing snapshots, judging regions, locating, refining), s, and the
  // looks settled before every sensor read.
  double detection_seconds() const { return detection_s_; }
  int settled_early() const { return settled_early_; }
  // The latest look's snapshot as the sensor gave it (its labels stay behind), null when that look
  // captured nothing (the camera never got there, the frame was lost or the detector failed).
  const sim::SensorFrame* last_frame() const { return look_ ? &look_->shot.frame : nullptr; }
  // A detector to ask in place of the fusion detector (region_judge.h), or null for the fusion one.
  // It must outlive the analyzer.
  void set_judge(RegionJudge* judge) { judge_ = judge; }

 protected:
  RegionAnalysis DoAnalyze(const Region& region, const detector::fusion::Settle& settle) override;
  std::vector<detector::fusion::Evidence> DoChildEvidence(const std::vector<Region>& children) override;
  planner::Refinement DoRefine(const detector::fusion::BoxEstimate& estimate, const std::vector<Region>& approach,
                               int max_snapshots, const detector::fusion::Settle& settle) override;

 private:
  struct Shot {
    bool ok = false;
    bool lost = false;  // the camera got there but the frame was lost
    std::string message;
    sim::RgbdFrame frame;
    Eigen::Isometry3d X_BC_reported;
    double time_s = 0, travel_m = 0;
  };
  // Moves the camera to look down at `centre` from `height` (lower if unreachable) and renders; with
  // `framed`, from the height that frames it as the IK turns the camera.
  Shot Capture(const Eigen::Vector2d& centre, double height, const Region* framed = nullptr);
  // IK for a view down at `centre` from `height`, lowered in 5 cm steps until reachable.
  sim::IkResult Reach(const Eigen::Vector2d& centre, double height) const;
  sim::CameraIntrinsics Intrinsics() const;
  // The detector's work on a shot, with the injected detector fault drawn first (and every sensor read
  // without ordered_sensors).
  detector::fusion::FusionDetector::Prepared Prepare(const Shot& shot);

  sim::World* world_;
  sim::Arm* arm_;
  sim::Renderer* renderer_;
  const detector::fusion::FusionDetector* detector_;
  double floor_z_;
  // The arm's stated accuracy, which the detector weights views by: the motion's pose error before
  // any injected fault (a fault is what the arm does not know of itself).
  detector::fusion::PoseUncertainty stated_accuracy_;
  ViewOptions options_;
  std::mt19937_64 rng_;
  int snapshots_ = 0;
  // The latest look's snapshot and its preparation (which shares the snapshot's images).
  struct Look {
    Shot shot;
    std::optional<detector::fusion::FusionDetector::Prepared> prepared;
  };
  std::unique_ptr<Look> look_;
  RegionJudge* judge_ = nullptr;
  // The judge's verdict on `region` in `shot` (the frame with the reported pose), timed.
  RegionVerdict AskJudge(const Shot& shot, const Region& region);
  double detection_s_ = 0;
  int settled_early_ = 0;
};

}  // namespace seeksim::scenarios
