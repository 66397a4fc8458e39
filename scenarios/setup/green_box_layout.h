#pragma once
// What a green-box trial (or dataset frame) lays out in the ST12 scene, drawn
// from the scenario's randomization: the clutter, the box (random, fixed or
// absent), look-alikes, an occluding bench and the box's colour.

#include <Eigen/Core>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "scenarios/experiments/green_box_scenario.h"
#include "scenarios/setup/green_box_setup.h"

namespace seeksim::scenarios {

struct PlacedLookalike {
  std::string kind;
  Eigen::Vector3d at = Eigen::Vector3d::Zero();                 // x, y, yaw
};

// What a trial laid out in the scene (also written into its JSON, so a report can draw it again).
struct GreenBoxLayout {
  bool present = false, clutter = true;
  Eigen::Vector3d box = Eigen::Vector3d::Zero();                // x, y, yaw
  std::vector<PlacedLookalike> lookalikes;
  std::optional<Eigen::Vector3d> occluder;                      // x, y, yaw
  Eigen::Vector3d colour = Eigen::Vector3d::Ones();             // the box's colour scale
  double luminosity = 1;                                        // the index's light scale (before the view's and the faults')
  std::string floor;                                            // FloorKinds()' name; empty = as modelled
  double box_specular = -1;                                     // the box's specular and shininess; < 0 = as modelled
  std::vector<LightSetting> lights;                             // the lights as set (empty = as modelled)
};

// The RGB of light of colour temperature `kelvin` (2000-10000 K), relative to 6500 K's white, at the
// same luminance: a blackbody's colour, interpolated in a table of it.
Eigen::Vector3d LightColour(double kelvin);

// Lays out trial (or dataset frame) `index` in the scene: clutter, box (random, fixed or absent),
// look-alikes, occluder and box colour, drawing from `rng`.
GreenBoxLayout SetUpGreenBoxTrial(GreenBoxScene& scene, const GreenBoxTrialOptions& options, int index, bool present,
                                  std::mt19937_64& rng);
// Where the occluding bench stands for a box at the origin: its board (30 x 20 cm) 12-17 cm off the box's
// centre in a random direction, so that it hides part of the box from above. Draws two numbers.
Eigen::Vector2d BenchOffset(std::mt19937_64& rng);
// Puts a recorded layout back into the scene.
void ApplyGreenBoxLayout(GreenBoxScene& scene, const GreenBoxLayout& layout);

}  // namespace seeksim::scenarios
