#include "planner/world_model.h"

#include <set>
#include <sstream>

#include "sim/check.h"

namespace seeksim::planner {

void WorldModel::Validate() const {
  SEEKSIM_THROW_UNLESS(table_point_B.allFinite(), "world model: table point (" << table_point_B.transpose() << ") is not finite");
  SEEKSIM_THROW_UNLESS(table_normal_B.allFinite() && table_normal_B.norm() > 1e-9,
                       "world model: table normal (" << table_normal_B.transpose() << ") is not a finite non-zero vector");
  std::set<std::string> names;
  for (const WorldObject& o : objects) {
    SEEKSIM_THROW_UNLESS(!o.name.empty(), "world model: an object has no name");
    SEEKSIM_THROW_UNLESS(names.insert(o.name).second, "world model: object '" << o.name << "' appears twice");
    SEEKSIM_THROW_UNLESS(o.centre_B.allFinite() && o.size.allFinite() && (o.size.array() >= 0).all(),
                         "world model: object '" << o.name << "' has centre (" << o.centre_B.transpose() << ") size ("
                                                 << o.size.transpose() << ")");
  }
  for (const FunctionalArea& a : areas) {
    SEEKSIM_THROW_UNLESS(!a.verb.empty(), "world model: area '" << a.name << "' has no verb");
    SEEKSIM_THROW_UNLESS(!a.footprint.isEmpty() && a.footprint.min().allFinite() && a.footprint.max().allFinite(),
                         "world model: area '" << a.name << "' has an empty or non-finite footprint");
  }
}

int WorldModel::IndexOf(const std::string& name) const {
  std::ostringstream known;
  for (size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].name == name) return static_cast<int>(i);
    known << (i ? ", " : "") << objects[i].name;
  }
  SEEKSIM_THROW("world model: no object '" << name << "' (known: " << known.str() << ")");
}

std::optional<int> WorldModel::AreaAt(const Eigen::Vector3d& p_B) const {
  std::optional<int> best;
  for (size_t i = 0; i < areas.size(); ++i) {
    if (!areas[i].footprint.contains(p_B.head<2>())) continue;
    if (!best || areas[i].footprint.volume() < areas[*best].footprint.volume()) best = static_cast<int>(i);
  }
  return best;
}

FunctionalArea AreaOfObject(const WorldObject& object, const std::string& verb, double margin) {
  SEEKSIM_THROW_UNLESS(margin >= 0, "functional area of '" << object.name << "': margin = " << margin << " must be >= 0");
  const Eigen::Vector2d half = 0.5 * object.size.head<2>() + Eigen::Vector2d::Constant(margin);
  const Eigen::Vector2d c = object.centre_B.head<2>();
  return FunctionalArea{object.name, verb, Eigen::AlignedBox2d(c - half, c + half)};
}

}  // namespace seeksim::planner
