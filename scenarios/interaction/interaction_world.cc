#include "scenarios/interaction/interaction_world.h"

#include <algorithm>
#include <map>
#include <set>

#include "detector/graph/kitchen_perception.h"
#include "detector/graph/scene_graph.h"
#include "detector/graph/target_detector.h"
#include "sim/check.h"
#include "sim/ground_truth.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios {
namespace graph = detector::graph;

namespace {

void AddAreas(const InteractionScenario& s, planner::WorldModel& w, std::ostream* log) {
  for (const AreaSpec& a : s.areas) {
    if (std::count(w.missing.begin(), w.missing.end(), a.object)) {
      if (log) *log << "  area '" << a.verb << "' is left out: its object '" << a.object << "' is missing\n";
      continue;
    }
    const int i = [&] {
      try {
        return w.IndexOf(a.object);
      } catch (const Error& e) {
        SEEKSIM_THROW(s.file << ": areas: object '" << a.object << "': " << e.what());
      }
    }();
    w.areas.push_back(planner::AreaOfObject(w.objects[i], a.verb, a.margin));
  }
}

// The world's objects by body name.
std::map<std::string, sim::ObjectTruth> BodiesByName(const sim::World& world) {
  std::map<std::string, sim::ObjectTruth> bodies;
  for (const sim::ObjectTruth& o : sim::ObjectsInWorld(world)) bodies[o.name] = o;
  return bodies;
}

// A known object's size as its model gives it (the body's box in its own frame), whatever its pose:
// what a robot's object catalogue holds.
Eigen::Vector3d ModelSize(const std::map<std::string, sim::ObjectTruth>& bodies, const std::string& name, const std::string& where) {
  const auto it = bodies.find(name);
  SEEKSIM_THROW_UNLESS(it != bodies.end(), where << ": no body '" << name << "' in the scene");
  return 2 * it->second.box_half_extents;
}

// Moves the wrist camera to look from eye at look_at and renders the frame with the scenario's sensor.
sim::RgbdFrame LookAndRender(sim::World& world, sim::Arm& arm, sim::Renderer& renderer, const InteractionScenario& s,
                             const Eigen::Vector3d& eye, const Eigen::Vector3d& look_at, std::mt19937_64& rng) {
  LookFrom(arm, eye, look_at, s.file + ": perception");
  sim::RenderOptions render;
  render.width = s.width;
  render.height = s.height;
  render.labels = false;
  sim::RgbdFrame frame = renderer.Render(world, world.camera_id(arm.camera()), render);
  std::mt19937_64 noise_rng(rng());
  sim::ApplySensorNoise(sim::SensorNoiseOptions::FromName(s.noise), noise_rng, frame);
  return frame;
}

}  // namespace

void LookFrom(sim::Arm& arm, const Eigen::Vector3d& eye, const Eigen::Vector3d& look_at, const std::string& where) {
  sim::IkOptions ik;
  ik.initial_guesses = {arm.joint_positions()};
  const sim::IkResult solution = arm.SolveIk(sim::LookAtPose(eye, look_at), ik);
  SEEKSIM_THROW_UNLESS(solution.solved(), where << ": the wrist camera cannot be at eye (" << eye.transpose() << ") looking at ("
                                                << look_at.transpose() << "): " << solution.message);
  const sim::MotionResult motion = arm.MoveTo(solution.q);
  SEEKSIM_THROW_UNLESS(motion.settled(), where << ": the arm did not settle at the view from (" << eye.transpose() << ") within "
                                               << motion.duration << " s");
}

planner::WorldModel WorldModelFromTruth(const sim::World& world, const InteractionScenario& s) {
  const std::map<std::string, sim::ObjectTruth> bodies = BodiesByName(world);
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
  AddAreas(s, w, nullptr);
  w.Validate();
  return w;
}

planner::WorldModel WorldModelFromDetection(sim::World& world, sim::Arm& arm, HandRig& rig, sim::Renderer& renderer,
                                            const InteractionScenario& s, const planner::WorldModel& truth,
                                            std::mt19937_64& rng, std::ostream& log) {
  SEEKSIM_THROW_UNLESS(s.camera_eye_B, s.file << ": world_model: detection needs the camera view (field 'camera')");
  rig.Hide();  // the person has not come yet
  std::vector<InteractionScenario::View> views = s.perception_views;
  views.push_back({*s.camera_eye_B, *s.camera_look_at_B});
  // The static objects with a template of their name, each perceived as a box behind its matched front.
  const std::vector<std::string> shipped = graph::ShippedTargets();
  std::map<std::string, graph::TargetDetector> front_detectors;
  for (const std::string& name : s.static_objects) {
    if (name != s.table && std::count(shipped.begin(), shipped.end(), name)) front_detectors.emplace(name, graph::TargetDetector::Load(name));
  }

  std::optional<graph::PerceivedTable> table;
  std::map<std::string, graph::PerceivedBox> fronted;
  std::vector<graph::TabletopObject> clusters;
  for (size_t v = 0; v < views.size(); ++v) {
    const sim::RgbdFrame frame = LookAndRender(world, arm, renderer, s, views[v].eye_B, views[v].look_at_B, rng);
    const graph::SceneGraph g = graph::SceneGraph::Build(frame);
    const std::optional<graph::PerceivedTable> seen = graph::PerceiveTable(g);
    const bool last = v + 1 == views.size();
    if (seen && (last || !table)) {
      // The table as seen from the session's view (the plane the drag moves on), else from the first view that saw one.
      table = seen;
      if (last) clusters = graph::FindTabletopObjects(g, seen->node);
    }
    for (const auto& [name, detector] : front_detectors) {
      if (fronted.count(name)) continue;
      const auto depth = s.front_depths.find(name);
      const auto box = graph::PerceiveFrontedBox(g, detector, depth != s.front_depths.end() ? depth->second
                                                                                           : InteractionScenario::default_front_depth);
      if (box) fronted.emplace(name, *box);
    }
  }
  SEEKSIM_THROW_UNLESS(table, s.file << ": world_model: detection: no table (a large surface facing up) in any view");

  planner::WorldModel w;
  for (const std::string& name : s.static_objects) {
    if (name == s.table) {
      w.objects.push_back({s.table, table->slab.centre_B, table->slab.size, false, "detection"});
    } else if (const auto box = fronted.find(name); box != fronted.end()) {
      w.objects.push_back({name, box->second.centre_B, box->second.size, false, "detection"});
    } else if (std::count(s.map_objects.begin(), s.map_objects.end(), name)) {
      planner::WorldObject o = truth.objects[truth.IndexOf(name)];
      o.source = "map";  // declared in the scenario as known from a stored map, not perceived
      w.objects.push_back(o);
    } else {
      log << "  static object '" << name << "' was not " << (front_detectors.count(name) ? "detected" : "perceived (no detector for it)")
          << " and is not in perception.map: it is missing\n";
      w.missing.push_back(name);
    }
  }
  // Recognition: each cluster takes the name of the known object closest to it in size, each name once;
  // the sizes compared are the objects' models', not their ground-truth boxes in this scene.
  const std::map<std::string, sim::ObjectTruth> bodies = BodiesByName(world);
  std::vector<Eigen::Vector3d> known_sizes;
  for (const std::string& name : s.tabletop_objects) known_sizes.push_back(ModelSize(bodies, name, s.file + ": objects.tabletop"));
  const std::vector<std::optional<size_t>> recognized = graph::RecognizeBySize(clusters, known_sizes);
  std::set<size_t> used;
  for (size_t k = 0; k < s.tabletop_objects.size(); ++k) {
    if (!recognized[k]) {
      log << "  tabletop object '" << s.tabletop_objects[k] << "' was not found: it is missing\n";
      w.missing.push_back(s.tabletop_objects[k]);
      continue;
    }
    used.insert(*recognized[k]);
    const graph::TabletopObject& c = clusters[*recognized[k]];
    w.objects.push_back({s.tabletop_objects[k], c.centre_B, c.size, true, "detection"});
  }
  for (size_t c = 0; c < clusters.size(); ++c) {
    if (!used.count(c)) w.objects.push_back({"object_" + std::to_string(c), clusters[c].centre_B, clusters[c].size, true, "detection"});
  }
  w.table_point_B = table->plane_point_B;
  w.table_normal_B = table->plane_normal_B;
  AddAreas(s, w, &log);
  w.Validate();
  return w;
}

}  // namespace seeksim::scenarios
