#pragma once
// The rigid parts of a world's objects, as 6D pose datasets annotate them: a link is a body with
// the descendants welded to it (reached without crossing a joint). A jointless object is one link;
// an articulated one (the pointing forearm, its hand, its index finger) one link per moving part.
// Ground truth for labels and scoring only.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "sim/world.h"

namespace seeksim::sim {

struct RigidLink {
  std::string name;         // the name of its first body (the link frame is that body's frame)
  int body = -1;            // that body
  int root = -1;            // the top-level body of the object it belongs to
  std::vector<int> bodies;  // the link's bodies, `body` first
  std::vector<int> geoms;   // their geoms, planes excluded
};

// Every link of the world's top-level bodies that has at least one non-plane geom, in body order.
std::vector<RigidLink> RigidLinks(const World& world);

}  // namespace seeksim::sim
