#include "sim/rigid_links.h"

namespace seeksim::sim {

std::vector<RigidLink> RigidLinks(const World& world) {
  const mjModel& m = world.model();
  // The body each body is welded to: itself when it has joints or hangs from the world.
  std::vector<int> link_of(m.nbody, -1);
  for (int b = 1; b < m.nbody; ++b) {
    const int parent = m.body_parentid[b];
    link_of[b] = (parent == 0 || m.body_jntnum[b] > 0) ? b : link_of[parent];
  }
  std::vector<RigidLink> links;
  std::vector<int> index_of(m.nbody, -1);
  for (int b = 1; b < m.nbody; ++b) {
    if (link_of[b] != b) continue;
    index_of[b] = static_cast<int>(links.size());
    RigidLink l;
    l.name = world.name_of(mjOBJ_BODY, b);
    l.body = b;
    l.root = m.body_rootid[b];
    links.push_back(l);
  }
  for (int b = 1; b < m.nbody; ++b) {
    if (link_of[b] != b) links[index_of[link_of[b]]].bodies.push_back(b);
  }
  for (RigidLink& l : links) l.bodies.insert(l.bodies.begin(), l.body);
  for (int g = 0; g < m.ngeom; ++g) {
    const int b = m.geom_bodyid[g];
    if (b == 0 || m.geom_type[g] == mjGEOM_PLANE) continue;
    links[index_of[link_of[b]]].geoms.push_back(g);
  }
  std::vector<RigidLink> with_geoms;
  for (RigidLink& l : links) {
    if (!l.geoms.empty()) with_geoms.push_back(std::move(l));
  }
  return with_geoms;
}

}  // namespace seeksim::sim
