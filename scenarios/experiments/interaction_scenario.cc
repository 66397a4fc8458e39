#include "scenarios/experiments/interaction_scenario.h"

#include <filesystem>
#include <set>

#include "scenarios/experiments/scenario_fields.h"
#include "scenarios/experiments/scenario_file.h"
#include "sim/check.h"
#include "sim/yaml_fields.h"

namespace seeksim::scenarios {

const options::Schema<InteractionScenario>& InteractionScenarioSchema() {
  using O = InteractionScenario;
  using options::Info;
  static const options::Schema<O> schema({
      SeedRow<O>(&O::seed, "the hand's jitter and the sensor noise come from this seed"),
      WidthRow<O>(&O::width, 4096),
      HeightRow<O>(&O::height, 4096),
      options::NumberField<O>(Info("frame_rate_hz", "--frame-rate-hz", "frames a second the camera takes").In({1, 120}), &O::frame_rate_hz),
      options::NumberField<O>(Info("duration_s", "--duration-s", "the session's length, s").In({0.1, 600}), &O::duration_s),
  });
  return schema;
}

InteractionScenario InteractionScenario::Load(const std::string& name_or_path) {
  const ScenarioFile f = OpenScenario(name_or_path, "interaction");
  return FromYaml(f.root, f.file);
}

namespace {

// perception: the views the robot looks from before the session, and the depths of the objects
// perceived by their fronts.
void ParsePerception(const YAML::Node& root, const std::string& w, InteractionScenario& s) {
  if (const YAML::Node p = root["perception"]) {
    const std::string at = w + ": perception";
    yaml::CheckKeys(p, {"views", "front_depths", "map"}, at);
    if (const YAML::Node d = p["front_depths"]) {
      SEEKSIM_THROW_UNLESS(d.IsMap(), at << ": field 'front_depths' must be a map of object to depth (m)");
      for (const auto& kv : d) {
        SEEKSIM_THROW_UNLESS(kv.first.IsScalar(), at << ": field 'front_depths' has a key that is not an object's name");
        const std::string name = kv.first.Scalar();
        s.front_depths[name] = yaml::NumberIn(d, name, 0.05, 2, at + ".front_depths");
      }
    }
    s.map_objects = yaml::Strings(p, "map", at);
    if (const YAML::Node views = p["views"]) {
      SEEKSIM_THROW_UNLESS(views.IsSequence(), at << ": field 'views' must be a list");
      for (size_t i = 0; i < views.size(); ++i) {
        const std::string v = at + ".views[" + std::to_string(i) + "]";
        yaml::CheckKeys(views[i], {"eye", "look_at"}, v);
        s.perception_views.push_back({yaml::Vector3(views[i], "eye", v), yaml::Vector3(views[i], "look_at", v)});
        SEEKSIM_THROW_UNLESS((s.perception_views.back().eye_B - s.perception_views.back().look_at_B).norm() > 0.1,
                             v << ": eye and look_at must be over 0.1 m apart");
      }
    }
  }
}

// objects (static and tabletop, each named once, the table among the static ones) and their areas.
void ParseObjectsAndAreas(const YAML::Node& root, const std::string& w, InteractionScenario& s) {
  const YAML::Node objects = root["objects"];
  SEEKSIM_THROW_UNLESS(objects, w << ": field 'objects' is missing");
  yaml::CheckKeys(objects, {"static", "tabletop"}, w + ": objects");
  s.static_objects = yaml::Strings(objects, "static", w + ": objects");
  s.tabletop_objects = yaml::Strings(objects, "tabletop", w + ": objects");
  SEEKSIM_THROW_UNLESS(!s.tabletop_objects.empty(), w << ": objects.tabletop must name at least one object");
  std::set<std::string> names;
  for (const auto* list : {&s.static_objects, &s.tabletop_objects}) {
    for (const std::string& n : *list) SEEKSIM_THROW_UNLESS(names.insert(n).second, w << ": objects: '" << n << "' is listed twice");
  }
  const std::set<std::string> statics(s.static_objects.begin(), s.static_objects.end());
  SEEKSIM_THROW_UNLESS(statics.count(s.table), w << ": field 'table' = '" << s.table << "' is not one of objects.static");
  for (const std::string& m : s.map_objects) {
    SEEKSIM_THROW_UNLESS(statics.count(m) && m != s.table,
                         w << ": perception.map: '" << m << "' is not one of objects.static other than the table");
  }

  if (const YAML::Node areas = root["areas"]) {
    SEEKSIM_THROW_UNLESS(areas.IsSequence(), w << ": field 'areas' must be a list");
    for (size_t i = 0; i < areas.size(); ++i) {
      const std::string at = w + ": areas[" + std::to_string(i) + "]";
      yaml::CheckKeys(areas[i], {"object", "verb", "margin"}, at);
      AreaSpec a{yaml::String(areas[i], "object", at), yaml::String(areas[i], "verb", at), yaml::NumberOr(areas[i], "margin", 0, 0, 1, at)};
      SEEKSIM_THROW_UNLESS(statics.count(a.object), at << ": field 'object' = '" << a.object << "' is not one of objects.static");
      s.areas.push_back(a);
    }
  }
}

void ParseInteractionOptions(const YAML::Node& root, const std::string& w, planner::InteractionOptions& o) {
  if (const YAML::Node i = root["interaction"]) {
    const std::string at = w + ": interaction";
    yaml::CheckKeys(i, {"select_s", "confirm_s", "dwell_s", "max_ray_distance", "max_gap_s", "drag_smoothing_s"}, at);
    o.select_s = yaml::NumberOr(i, "select_s", o.select_s, 0, 60, at);
    o.confirm_s = yaml::NumberOr(i, "confirm_s", o.confirm_s, 0, 60, at);
    o.dwell_s = yaml::NumberOr(i, "dwell_s", o.dwell_s, 0, 60, at);
    o.max_ray_distance = yaml::NumberOr(i, "max_ray_distance", o.max_ray_distance, 0.001, 2, at);
    o.max_gap_s = yaml::NumberOr(i, "max_gap_s", o.max_gap_s, 0, 10, at);
    o.drag_smoothing_s = yaml::NumberOr(i, "drag_smoothing_s", o.drag_smoothing_s, 0, 10, at);
  }
}

// hand: its jitter and its keyframes (read by HandTrajectory).
void ParseHand(const YAML::Node& root, const std::string& w, InteractionScenario& s) {
  const YAML::Node hand = root["hand"];
  SEEKSIM_THROW_UNLESS(hand, w << ": field 'hand' is missing");
  yaml::CheckKeys(hand, {"jitter", "keyframes"}, w + ": hand");
  if (const YAML::Node j = hand["jitter"]) {
    const std::string at = w + ": hand.jitter";
    yaml::CheckKeys(j, {"position_m", "angle_deg"}, at);
    s.jitter_position_m = yaml::NumberOr(j, "position_m", 0, 0, 0.05, at);
    s.jitter_angle_deg = yaml::NumberOr(j, "angle_deg", 0, 0, 10, at);
  }
  s.keyframes = hand["keyframes"];
  SEEKSIM_THROW_UNLESS(s.keyframes && s.keyframes.IsSequence() && s.keyframes.size() > 0,
                       w << ": hand.keyframes must be a non-empty list");
}

}  // namespace

InteractionScenario InteractionScenario::FromYaml(const YAML::Node& root, const std::string& file) {
  return ParseScenario(root, file, &InteractionScenario::Parse);
}

InteractionScenario InteractionScenario::Parse(const YAML::Node& root, const std::string& file) {
  InteractionScenario s;
  s.file = file;
  s.name = std::filesystem::path(file).stem().string();
  const std::string& w = file;
  InteractionScenarioSchema().Read(root, s, w,
                                   {"kind", "scene", "camera", "sensor_noise", "world_model", "perception", "table", "objects", "areas",
                                    "interaction", "hand", "expect"});
  const std::string kind = yaml::String(root, "kind", w);
  SEEKSIM_THROW_UNLESS(kind == "interaction", w << ": field 'kind' = '" << kind << "' must be 'interaction'");
  s.scene = yaml::StringOr(root, "scene", s.scene, w);
  if (const YAML::Node c = root["camera"]) {
    const std::string at = w + ": camera";
    yaml::CheckKeys(c, {"eye", "look_at"}, at);
    s.camera_eye_B = yaml::Vector3(c, "eye", at);
    s.camera_look_at_B = yaml::Vector3(c, "look_at", at);
    SEEKSIM_THROW_UNLESS((*s.camera_eye_B - *s.camera_look_at_B).norm() > 0.1, at << ": eye and look_at must be over 0.1 m apart");
  }
  s.noise = ReadSensorNoise(root, s.noise, w, std::filesystem::path(file).parent_path().string());
  s.world_model = yaml::StringOr(root, "world_model", s.world_model, w);
  SEEKSIM_THROW_UNLESS(s.world_model == "ground_truth" || s.world_model == "detection",
                       w << ": field 'world_model' = '" << s.world_model << "' must be ground_truth or detection");
  s.table = yaml::StringOr(root, "table", s.table, w);
  ParsePerception(root, w, s);
  ParseObjectsAndAreas(root, w, s);
  ParseInteractionOptions(root, w, s.interaction);
  ParseHand(root, w, s);
  if (const YAML::Node e = root["expect"]) {
    yaml::CheckKeys(e, {"command"}, w + ": expect");
    s.expected_command = yaml::String(e, "command", w + ": expect");
    if (s.expected_command == "none") s.expected_command.clear();
  }
  return s;
}

}  // namespace seeksim::scenarios
