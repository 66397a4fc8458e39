#pragma once
// How a simulated scene places a target for a frame (datasets, Table III, detection trials) and reads
// its ground truth: a strategy per kind of target, named by the target's template file (`placer:`).
//   drawer_cabinet  the Baxter's drawer cabinet moved, turned and scaled (seed 000's Table III set)
//   hand            the scripted forearm and pointing hand, articulated
//   (none)          the target's scene file (models/targets/TARGET.yaml) moves one of its instances
// A new target is a template file and a scene file; a placer of its own is registered here once.

#include <Eigen/Geometry>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "scenarios/setup/target_dataset.h"
#include "sim/world.h"

namespace seeksim::scenarios {

// Moves one target in the world for a frame and reads its ground truth.
class TargetPlacer {
 public:
  virtual ~TargetPlacer() = default;
  // Places the target (or takes it out of view) and returns the point the camera looks at.
  virtual Eigen::Vector3d Place(bool present, std::mt19937_64& rng) = 0;
  // Where the wrist camera looks from, given the arm's home eye and the look-at point (the default: the
  // home eye moved by up to 10 cm).
  virtual Eigen::Vector3d Eye(const Eigen::Vector3d& home_eye, const Eigen::Vector3d& look, std::mt19937_64& rng) const;
  virtual void ReadTruth(TargetTruth& truth) const = 0;
  virtual bool IsTargetBody(int body) const = 0;
  virtual void Restore() = 0;
};

// The placer of `target`'s template, or its scene file's; throws naming an unregistered placer.
std::unique_ptr<TargetPlacer> MakePlacer(const std::string& target, sim::World& world);
// The registered placers' names: drawer_cabinet, hand.
std::vector<std::string> TargetPlacerNames();

}  // namespace seeksim::scenarios
