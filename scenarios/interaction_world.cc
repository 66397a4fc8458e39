#include "scenarios/interaction_world.h"

#include <map>

#include "sim/check.h"
#include "sim/ground_truth.h"

namespace seeksim::scenarios {

planner::WorldModel WorldModelFromTruth(const sim::World& world, const InteractionScenario& s) {
  std::map<std::string, sim::ObjectTruth> bodies;
  for (const sim::ObjectTruth& o : sim::ObjectsInWorld(world)) bodies[o.name] = o;
  planner::WorldModel w;
  for (const auto& [names, movable] : {std::pair{&s.static_objects, false}, std::pair{&s.tabletop_objects, true}}) {
    for (const std::string& name : *names) {
      const auto it = bodies.find(name);
      SEEKSIM_THROW_UNLESS(it != bodies.end(), s.file << ": objects: no body '" << name << "' in scene '" << s.scene << "'");
      const sim::ObjectTruth& o = it->second;
      // The body's box, axis-aligned in the base frame.
      const Eigen::Vector3d size = 2 * (o.X_BO.linear().cwiseAbs() * o.box_half_extents);
      w.objects.push_back({name, o.X_BO * o.box_center_O, size, movable, "ground_truth"});
    }
  }
  const planner::WorldObject& table = w.objects[w.IndexOf(s.table)];
  w.table_point_B = table.centre_B + Eigen::Vector3d(0, 0, 0.5 * table.size.z());
  w.table_normal_B = Eigen::Vector3d::UnitZ();
  for (const AreaSpec& a : s.areas) w.areas.push_back(planner::AreaOfObject(w.objects[w.IndexOf(a.object)], a.verb, a.margin));
  w.Validate();
  return w;
}

}  // namespace seeksim::scenarios
