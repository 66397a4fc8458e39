#include "scenarios/interaction/interaction_world.h"

#include <algorithm>
#include <map>
#include <set>

#include "detector/graph/scene_graph.h"
#include "detector/graph/tabletop_objects.h"
#include "detector/graph/target_detector.h"
#include "sim/check.h"
#include "sim/ground_truth.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios {
namespace graph = detector::graph;

namespace {

void AddAreas(const InteractionScenario& s, planner::WorldModel& w) {
  for (const AreaSpec& a : s.areas) {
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
  AddAreas(s, w);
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
  const graph::TargetDetector microwave_detector = graph::TargetDetector::Load("microwave");
  const bool wants_microwave = std::count(s.static_objects.begin(), s.static_objects.end(), "microwave") > 0;

  std::optional<planner::WorldObject> table, microwave;
  Eigen::Vector3d plane_point = Eigen::Vector3d::Zero(), plane_normal = Eigen::Vector3d::UnitZ();
  std::vector<graph::TabletopObject> clusters;
  for (size_t v = 0; v < views.size(); ++v) {
    const sim::RgbdFrame frame = LookAndRender(world, arm, renderer, s, views[v].eye_B, views[v].look_at_B, rng);
    const graph::SceneGraph g = graph::SceneGraph::Build(frame);
    const std::optional<int> t = graph::FindTable(g);
    const bool last = v + 1 == views.size();
    if (t && (last || !table)) {
      // The table as seen from the session's view (the plane the drag moves on), else from the first view that saw one.
      const graph::SurfaceNode& n = g.nodes()[*t];
      const Eigen::Vector3d half = 0.5 * (n.axis1_B.cwiseAbs() * n.extent1 + n.axis2_B.cwiseAbs() * n.extent2);
      plane_point = n.centre_B;
      plane_normal = n.normal_B.z() >= 0 ? n.normal_B : Eigen::Vector3d(-n.normal_B);
      // The table as a thin slab whose top is the plane.
      table = planner::WorldObject{s.table, n.centre_B - Eigen::Vector3d(0, 0, 0.02), 2 * half + Eigen::Vector3d(0, 0, 0.04),
                                   false, "detection"};
      if (last) clusters = graph::FindTabletopObjects(g, *t);
    }
    if (wants_microwave && !microwave) {
      // The largest surface that plays the microwave template's front.
      const graph::GraphDetections d = microwave_detector.Detect(g);
      std::optional<int> best;
      for (int id : d.matched_nodes) {
        if (!best || g.nodes()[id].pixels.size() > g.nodes()[*best].pixels.size()) best = id;
      }
      if (best) {
        const graph::SurfaceNode& n = g.nodes()[*best];
        const bool first_is_vertical = std::abs(n.axis1_B.z()) > std::abs(n.axis2_B.z());
        const double height = first_is_vertical ? n.extent1 : n.extent2, width = first_is_vertical ? n.extent2 : n.extent1;
        const Eigen::Vector3d outward = n.normal_B;  // towards the camera
        const Eigen::Vector3d centre = n.centre_B - 0.5 * s.microwave_depth * outward;
        const bool faces_x = std::abs(outward.x()) > std::abs(outward.y());
        microwave = planner::WorldObject{"microwave", centre,
                                         faces_x ? Eigen::Vector3d(s.microwave_depth, width, height)
                                                 : Eigen::Vector3d(width, s.microwave_depth, height),
                                         false, "detection"};
      }
    }
  }
  SEEKSIM_THROW_UNLESS(table, s.file << ": world_model: detection: no table (a large surface facing up) in any view");

  planner::WorldModel w;
  for (const std::string& name : s.static_objects) {
    if (name == s.table) {
      w.objects.push_back(*table);
    } else if (name == "microwave" && microwave) {
      w.objects.push_back(*microwave);
    } else {
      planner::WorldObject stored = truth.objects[truth.IndexOf(name)];
      if (name == "microwave") log << "  the microwave was not detected; it comes from the stored map\n";
      w.objects.push_back(stored);
    }
  }
  // Recognition: each cluster takes the name of the known object closest to it in size, each name once.
  std::set<size_t> used;
  for (const std::string& name : s.tabletop_objects) {
    const Eigen::Vector3d nominal = truth.objects[truth.IndexOf(name)].size;
    std::optional<size_t> best;
    for (size_t c = 0; c < clusters.size(); ++c) {
      if (used.count(c)) continue;
      if (!best || (clusters[c].size - nominal).norm() < (clusters[*best].size - nominal).norm()) best = c;
    }
    if (best && (clusters[*best].size - nominal).norm() < 0.08) {
      used.insert(*best);
      w.objects.push_back({name, clusters[*best].centre_B, clusters[*best].size, true, "detection"});
    } else {
      log << "  tabletop object '" << name << "' was not found\n";
    }
  }
  for (size_t c = 0; c < clusters.size(); ++c) {
    if (!used.count(c)) w.objects.push_back({"object_" + std::to_string(c), clusters[c].centre_B, clusters[c].size, true, "detection"});
  }
  w.table_point_B = plane_point;
  w.table_normal_B = plane_normal;
  AddAreas(s, w);
  w.Validate();
  return w;
}

}  // namespace seeksim::scenarios
