#pragma once
// The interaction's world model (seed 000 section VII.A): the large static
// objects (table, shelf, microwave, fridge), the tabletop objects a person can
// select and drag, the tabletop plane the drag moves on, and the functional
// areas an object can be dragged into (the microwave: heat, ...). Filled from
// ground truth or from the project's own detection; the planner only reads it.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace seeksim::planner {

struct WorldObject {
  std::string name;
  Eigen::Vector3d centre_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // full extents along the base axes, m
  bool movable = true;   // a tabletop object that can be selected and dragged
  std::string source;    // "ground_truth" or "detection"
};

// Dragging an object into `footprint` (a box in the tabletop plane's x-y, base frame) and holding it
// there emits "<verb the object>".
struct FunctionalArea {
  std::string name;   // the object that defines it, e.g. "microwave"
  std::string verb;   // e.g. "heat"
  Eigen::AlignedBox2d footprint;
};

struct WorldModel {
  std::vector<WorldObject> objects;
  std::vector<FunctionalArea> areas;
  Eigen::Vector3d table_point_B = Eigen::Vector3d::Zero();   // a point on the tabletop plane
  Eigen::Vector3d table_normal_B = Eigen::Vector3d::UnitZ();  // unit, up
  // Objects the model was asked to hold that perception did not find (they are not in `objects`).
  std::vector<std::string> missing;

  // Throws seeksim::Error on non-finite values, a zero normal, empty footprints or repeated names.
  void Validate() const;
  // The object named `name`; throws naming it and the known ones when there is none.
  int IndexOf(const std::string& name) const;
  // The smallest area whose footprint holds p's x-y; empty when none does.
  std::optional<int> AreaAt(const Eigen::Vector3d& p_B) const;
};

// The area of `object` (its x-y extent around its centre) grown by `margin` on every side.
FunctionalArea AreaOfObject(const WorldObject& object, const std::string& verb, double margin);

}  // namespace seeksim::planner
