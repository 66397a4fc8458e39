#pragma once
// The ST12 green-box set-up shared by training and trials: the scene, its
// arm, placing the box (or taking it away), and its ground truth (for
// labels and scoring only).

#include <Eigen/Geometry>
#include <array>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "scenarios/experiments/green_box_scenario.h"
#include "sim/arm.h"
#include "sim/renderer.h"
#include "sim/world.h"

namespace seeksim::scenarios {

// One light of the scene as a trial sets it: on or off, its direction, and its colour as a factor of
// the modelled one (per channel).
struct LightSetting {
  std::string name;
  bool active = true;
  Eigen::Vector3d dir = -Eigen::Vector3d::UnitZ();
  Eigen::Vector3d colour = Eigen::Vector3d::Ones();
};

struct GreenBoxScene {
  std::unique_ptr<sim::World> world;
  std::unique_ptr<sim::Arm> arm;
  std::unique_ptr<sim::Renderer> renderer;
  int box_body = -1;
  std::map<std::string, int> lookalike_bodies;  // by kind
  int occluder_body = -1;
  int box_material = -1;
  std::vector<int> clutter_bodies;       // clutter_*
  std::vector<Eigen::Vector3d> clutter_home;
  std::vector<LightSetting> lights_home;  // every light as modelled, in model order
  std::vector<std::array<float, 9>> light_colours_home;  // ambient, diffuse, specular
  float box_specular_home = 0, box_shininess_home = 0;
  int floor_geom = -1;
  std::map<std::string, int> floor_materials;  // by FloorKinds()' name

  // Loads models/scenes/st12_green_box.xml at its home keyframe.
  static GreenBoxScene Load();
  // Puts the box on the floor at (x, y) with yaw (a static body, like the look-alikes); mj_forward.
  void PlaceBox(double x, double y, double yaw);
  // Moves the box far outside the workspace (the "absent" case).
  void RemoveBox();
  // A look-alike on the floor at (x, y) turned by yaw; every look-alike back outside the workspace.
  // Throws naming the kind when it is not one of LookalikeKinds().
  void PlaceLookalike(const std::string& kind, double x, double y, double yaw);
  void RemoveLookalikes();
  // The bench over (x, y) turned by yaw, or back at (-6, 6).
  void PlaceOccluder(double x, double y, double yaw);
  void RemoveOccluder();
  // Scales the box's colour (its material multiplies its texture) per channel; (1, 1, 1) = as modelled.
  void SetBoxColour(const Eigen::Vector3d& scale);
  // The floor of that kind (FloorKinds()); "" = as modelled (beige). Throws on an unknown kind.
  void SetFloor(const std::string& kind);
  // The box material's specular and shininess; < 0 = as modelled.
  void SetBoxSpecular(double specular);
  // Every light as modelled, then those of `lights` by name; mj_forward. Throws on an unknown name.
  void SetLights(const std::vector<LightSetting>& lights);
  // The clutter where the scene has it, or all of it far outside the workspace.
  void SetClutter(bool present);
  // Ground truth: the box centre and yaw.
  Eigen::Vector3d BoxCentre() const;
  double BoxYaw() const;
  // Whether a box-sized object at p stays clear of the arm's base and of every other object on the
  // floor but `moving` (by their ground-truth footprints), `margin` metres from them.
  bool Clear(const Eigen::Vector2d& p, double margin, int moving) const;
  // A uniformly random placement in the workspace that keeps the box clear
  // of the arm's base and of the clutter (by their ground-truth footprints).
  // `moving`: the body to be placed there (default: the box).
  Eigen::Vector3d RandomPlacement(std::mt19937_64& rng, double half_side = 0.57, int moving = -1) const;
};

}  // namespace seeksim::scenarios
