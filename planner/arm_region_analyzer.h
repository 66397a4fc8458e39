#pragma once
// The closed-loop RegionAnalyzer: for each region, a camera pose above its
// centre looking straight down from the height at which the region (plus
// half a box) fills the vertical field of view; the arm's IK (free roll)
// and physics take the camera there; the frame is rendered with the sensor
// model and scored by the fusion detector with the pose the arm reports.

#include <cstdint>
#include <random>
#include <string>

#include "detector/fusion/fusion_detector.h"
#include "planner/region_analyzer.h"
#include "sim/arm.h"
#include "sim/fault_injection.h"
#include "sim/renderer.h"
#include "sim/sensor_noise.h"

namespace seeksim::planner {

struct ViewOptions {
  int width = 640;
  int height = 480;
  double min_height = 0.2;        // m above the floor
  double max_height = 0.9;        // m above the floor
  double border = 0.06;           // m added around a region (half the box length)
  double light_scale = 1.0;
  sim::SensorNoiseOptions noise;  // default: perfect sensor
  sim::IkOptions ik;
  sim::MotionOptions motion;
  // Refinement after FOUND: views straight above the estimate from these heights.
  std::vector<double> refine_heights = {0.35, 0.25};
  sim::FaultOptions faults;       // injected faults (luminosity and arm error add to the above)
  std::uint64_t seed = 1;         // sensor noise, fault and pose-error draws
};

class ArmRegionAnalyzer final : public RegionAnalyzer {
 public:
  ArmRegionAnalyzer(sim::World& world, sim::Arm& arm, sim::Renderer& renderer,
                    const detector::fusion::FusionDetector& detector, double floor_z, ViewOptions options);
  std::string name() const override { return "arm+fusion"; }

  // The camera pose (optical frame) that frames `region`, before IK.
  Eigen::Isometry3d ViewPose(const Eigen::Vector2d& centre, double height_above_floor) const;
  double ViewHeight(const Region& region) const;
  int snapshots() const { return snapshots_; }

 protected:
  RegionAnalysis DoAnalyze(const Region& region, const std::vector<Region>& children) override;
  std::optional<detector::fusion::BoxEstimate> DoRefine(const detector::fusion::BoxEstimate& estimate,
                                                        int* snapshots) override;

 private:
  struct Shot {
    bool ok = false;
    bool lost = false;  // the camera got there but the frame was lost
    std::string message;
    sim::RgbdFrame frame;
    Eigen::Isometry3d X_BC_reported;
    double time_s = 0, travel_m = 0;
  };
  // Moves the camera to look down at `centre` from `height` (lower if unreachable) and renders.
  Shot Capture(const Eigen::Vector2d& centre, double height);
  // The detector's work on a shot, with the injected detector fault drawn first.
  detector::fusion::FusionDetector::Prepared Prepare(const Shot& shot);

  sim::World* world_;
  sim::Arm* arm_;
  sim::Renderer* renderer_;
  const detector::fusion::FusionDetector* detector_;
  double floor_z_;
  ViewOptions options_;
  std::mt19937_64 rng_;
  int snapshots_ = 0;
};

}  // namespace seeksim::planner
