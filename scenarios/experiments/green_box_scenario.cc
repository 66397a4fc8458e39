#include "scenarios/experiments/green_box_scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "scenarios/experiments/scenario_fields.h"
#include "scenarios/experiments/scenario_file.h"
#include "sim/check.h"
#include "sim/yaml_fields.h"

namespace seeksim::scenarios {

const std::vector<std::string>& LookalikeKinds() {
  static const std::vector<std::string> kinds = {"tin", "printed_box", "bottle_pack"};
  return kinds;
}

const std::vector<std::string>& FloorKinds() {
  static const std::vector<std::string> kinds = {"beige", "wood", "carpet", "lino", "pattern"};
  return kinds;
}

const std::vector<std::string>& GreenThingKinds() {
  static const std::vector<std::string> kinds = {"ball", "mat", "mug"};
  return kinds;
}

std::string LookalikeKindList() {
  const std::vector<std::string>& k = LookalikeKinds();
  std::string list;
  for (size_t i = 0; i < k.size(); ++i) list += (i == 0 ? "" : i + 1 == k.size() ? " or " : ", ") + k[i];
  return list;
}

const options::Schema<GreenBoxTrialOptions>& GreenBoxRunSchema() {
  using O = GreenBoxTrialOptions;
  using options::Info;
  static const options::Schema<O> schema({
      SeedRow<O>(&O::seed),
      TrialsRow<O>(&O::trials),
      // In the order of DetectorProfile.
      options::ChoiceField<O>(Info("detector", "--detector", "whose sensors judge the looks: seeksim, or paper (seed 001's section 4 as "
                                                            "written, trained as its section 6)")
                                  .OneOf({"seeksim", "paper"}),
                              &O::detector),
      options::NumberField<O>(Info("absent_rate", "--absent-rate", "fraction of trials without the box (they should end \"absent\")").In({0, 1}),
                              &O::absent_rate),
      options::NumberField<O>(Info("success_error_mm", "--success-error-mm", "a found box counts within this distance (3D, mm) of its true centre")
                                  .In({0.1, 1000}),
                              &O::success_error_mm),
      options::BooleanField<O>(Info("clutter", "--clutter", "the scene's red, blue, yellow, card and white clutter stays in the workspace"),
                               &O::clutter),
  });
  return schema;
}

const options::Schema<GreenBoxTrialOptions>& GreenBoxCameraSchema() {
  using O = GreenBoxTrialOptions;
  using options::Info;
  static const options::Schema<O> schema({
      options::ChoiceField<O>(Info("sensor", "--sensor", "what reaches the detector: colour (the paper's ST-MC33, no depth) or rgbd")
                                  .OneOf({CameraSensorName(CameraSensor::kColour), CameraSensorName(CameraSensor::kRgbd)}),
                              [](O& o) -> CameraSensor& { return o.view.sensor; }),
      WidthRow<O>([](O& o) -> int& { return o.view.width; }),
      HeightRow<O>([](O& o) -> int& { return o.view.height; }),
  });
  return schema;
}

const options::Schema<GreenBoxTrialOptions>& GreenBoxArmSchema() {
  using O = GreenBoxTrialOptions;
  using options::Info;
  static const options::Schema<O> schema({
      options::ConvertedNumberField<O>(Info("pose_error_mm", "--pose-error-mm",
                                         "the arm's reported camera pose differs from the true one: per-axis sigma, mm")
                                        .In({0, 200}),
                                       [](O& o) -> double& { return o.view.motion.pose_error_position; },
                                       [](double mm) { return mm / 1000; }, [](double m) { return m * 1000; }),
      options::ConvertedNumberField<O>(Info("pose_error_deg", "--pose-error-deg", "... and its angle, per-axis sigma, degrees").In({0, 30}),
                                       [](O& o) -> double& { return o.view.motion.pose_error_angle; },
                                       [](double deg) { return deg * M_PI / 180; }, [](double rad) { return rad * 180 / M_PI; }),
  });
  return schema;
}

namespace {

void ParseBox(const YAML::Node& b, const std::string& w, GreenBoxTrialOptions& o) {
  const std::string at = w + ": box";
  yaml::CheckKeys(b, {"positions", "colour_jitter"}, at);
  o.colour_jitter = yaml::NumberOr(b, "colour_jitter", 0, 0, 0.5, at);
  if (const YAML::Node p = b["positions"]) {
    SEEKSIM_THROW_UNLESS(p.IsSequence() && p.size() > 0, at << ": field 'positions' must be a non-empty list of [x, y, yaw_deg]");
    for (size_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector3d v = yaml::Vector3(p[i], at + ".positions[" + std::to_string(i) + "]");
      SEEKSIM_THROW_UNLESS(std::abs(v.x()) <= 0.57 && std::abs(v.y()) <= 0.57,
                           at << ".positions[" << i << "] = [" << v.x() << ", " << v.y()
                              << "] lies outside the 1.14 m workspace");
      o.positions.emplace_back(v.x(), v.y(), v.z() * M_PI / 180);
    }
  }
}

void ParseLighting(const YAML::Node& l, const std::string& w, GreenBoxTrialOptions& o) {
  const std::string at = w + ": lighting";
  yaml::CheckKeys(l, {"luminosity", "luminosities"}, at);
  SEEKSIM_THROW_UNLESS(!(l["luminosity"] && l["luminosities"]), at << ": give 'luminosity' (a range) or 'luminosities' (a list), not both");
  if (l["luminosity"]) {
    std::tie(o.luminosity_min, o.luminosity_max) = yaml::Range(l, "luminosity", at);
    SEEKSIM_THROW_UNLESS(o.luminosity_min >= 0.05 && o.luminosity_max <= 4,
                         at << ": field 'luminosity' = [" << o.luminosity_min << ", " << o.luminosity_max << "] must lie in [0.05, 4]");
  }
  o.luminosities = yaml::Numbers(l, "luminosities", 0.05, 4, at);
  SEEKSIM_THROW_UNLESS(!l["luminosities"] || !o.luminosities.empty(), at << ": field 'luminosities' must not be empty");
}

// A [min, max] of `map`'s `key` within [lo, hi] (whole numbers when `whole`).
std::pair<double, double> RangeIn(const YAML::Node& map, const char* key, double lo, double hi, bool whole, const std::string& at) {
  const auto [a, b] = yaml::Range(map, key, at);
  SEEKSIM_THROW_UNLESS(a >= lo && b <= hi && (!whole || (a == std::floor(a) && b == std::floor(b))),
                       at << ": field '" << key << "' = [" << a << ", " << b << "] must be " << (whole ? "whole numbers " : "") << "in ["
                          << lo << ", " << hi << "]");
  return {a, b};
}

void ParseLookalikes(const YAML::Node& d, const std::string& w, GreenBoxTrialOptions& o) {
  const std::string at = w + ": lookalikes";
  yaml::CheckKeys(d, {"count", "kinds"}, at);
  if (d["count"]) {
    const auto [lo, hi] = RangeIn(d, "count", 0, 3, true, at);
    o.lookalikes_min = static_cast<int>(lo);
    o.lookalikes_max = static_cast<int>(hi);
  }
  if (d["kinds"]) {
    o.lookalike_kinds = yaml::Strings(d, "kinds", at);
    SEEKSIM_THROW_UNLESS(!o.lookalike_kinds.empty(), at << ": field 'kinds' must not be empty");
    for (size_t i = 0; i < o.lookalike_kinds.size(); ++i) {
      const std::string& k = o.lookalike_kinds[i];
      SEEKSIM_THROW_UNLESS(std::find(LookalikeKinds().begin(), LookalikeKinds().end(), k) != LookalikeKinds().end(),
                           at << ": field 'kinds' has '" << k << "': use " << LookalikeKindList());
      SEEKSIM_THROW_UNLESS(std::find(o.lookalike_kinds.begin(), o.lookalike_kinds.begin() + i, k) == o.lookalike_kinds.begin() + i,
                           at << ": field 'kinds' names '" << k << "' twice (the scene has one of each)");
    }
  }
  SEEKSIM_THROW_UNLESS(o.lookalikes_max <= static_cast<int>(o.lookalike_kinds.size()),
                       at << ": field 'count' asks for up to " << o.lookalikes_max << " but 'kinds' names "
                          << o.lookalike_kinds.size() << " (the scene has one of each)");
}

void ParseWorld(const YAML::Node& d, const std::string& w, GreenBoxTrialOptions& o) {
  const std::string at = w + ": world";
  yaml::CheckKeys(d, {"floors", "green_things", "box_specular", "lamps", "light_temperature_k", "sun_tilt_deg"}, at);
  GreenBoxWorld& v = o.world;
  if (d["floors"]) {
    v.floors = yaml::Strings(d, "floors", at);
    SEEKSIM_THROW_UNLESS(!v.floors.empty(), at << ": field 'floors' must not be empty");
    for (const std::string& f : v.floors) {
      if (std::find(FloorKinds().begin(), FloorKinds().end(), f) != FloorKinds().end()) continue;
      std::string names;
      for (const std::string& k : FloorKinds()) names += (names.empty() ? "" : ", ") + k;
      SEEKSIM_THROW(at << ": field 'floors' has '" << f << "': use " << names);
    }
  }
  if (d["green_things"]) {
    const auto [lo, hi] = RangeIn(d, "green_things", 0, static_cast<double>(GreenThingKinds().size()), true, at);
    v.green_things_min = static_cast<int>(lo), v.green_things_max = static_cast<int>(hi);
  }
  if (d["box_specular"]) std::tie(v.box_specular_min, v.box_specular_max) = RangeIn(d, "box_specular", 0, 1, false, at);
  if (d["lamps"]) {
    const auto [lo, hi] = RangeIn(d, "lamps", 0, 2, true, at);
    v.lamps_min = static_cast<int>(lo), v.lamps_max = static_cast<int>(hi);
  }
  if (d["light_temperature_k"]) std::tie(v.temperature_min_k, v.temperature_max_k) = RangeIn(d, "light_temperature_k", 2000, 10000, false, at);
  if (d["sun_tilt_deg"]) v.sun_tilt_max_deg = yaml::NumberIn(d, "sun_tilt_deg", 0, 60, at);
}

GreenBoxTrialOptions ParseGreenBox(const YAML::Node& root, const std::string& w) {
  GreenBoxTrialOptions o;
  o.scenario = std::filesystem::path(w).stem().string();
  GreenBoxRunSchema().Read(root, o, w,
                           {"kind", "policy", "model", "camera", "box", "lighting", "lookalikes", "occluder", "world", "search", "arm", "faults"});
  const std::string kind = yaml::String(root, "kind", w);
  SEEKSIM_THROW_UNLESS(kind == "green_box", w << ": field 'kind' = '" << kind << "' must be 'green_box'");
  o.policy = yaml::StringOr(root, "policy", o.policy, w);
  const std::vector<std::string> policies = planner::SearchPolicyNames();
  if (std::find(policies.begin(), policies.end(), o.policy) == policies.end()) {
    std::string names;
    for (size_t i = 0; i < policies.size(); ++i) names += (i == 0 ? "" : i + 1 == policies.size() ? " or " : ", ") + policies[i];
    SEEKSIM_THROW(w << ": field 'policy' = '" << o.policy << "' must be " << names);
  }
  o.model_dir = yaml::StringOr(root, "model", o.model_dir, w);
  o.view.noise = sim::SensorNoiseOptions::StMc33();  // the colour camera's, unless the camera section says otherwise
  if (const YAML::Node c = root["camera"]) {
    const std::string at = w + ": camera";
    GreenBoxCameraSchema().Read(c, o, at, {"sensor_noise"});
    const char* fallback = o.view.sensor == CameraSensor::kColour ? "st_mc33" : "none";
    o.view.noise = sim::SensorNoiseOptions::FromName(ReadSensorNoise(c, fallback, at, std::filesystem::path(w).parent_path().string()));
  }
  if (const YAML::Node b = root["box"]) ParseBox(b, w, o);
  if (const YAML::Node l = root["lighting"]) ParseLighting(l, w, o);
  if (const YAML::Node d = root["lookalikes"]) ParseLookalikes(d, w, o);
  if (const YAML::Node d = root["occluder"]) {
    const std::string at = w + ": occluder";
    yaml::CheckKeys(d, {"present"}, at);
    o.occluder = yaml::BooleanOr(d, "present", false, at);
  }
  if (const YAML::Node d = root["world"]) ParseWorld(d, w, o);
  if (const YAML::Node s = root["search"]) ReadGreenBoxSearch(s, w, o);
  if (const YAML::Node a = root["arm"]) GreenBoxArmSchema().Read(a, o, w + ": arm");
  o.view.faults = ReadFaults(root, w);
  // Fixed positions: by default one trial for each position under each luminosity.
  const int grid = o.positions.empty() ? 0 : static_cast<int>(o.positions.size() * std::max<size_t>(1, o.luminosities.size()));
  if (!root["trials"] && grid > 0) o.trials = grid;
  return o;
}

}  // namespace

void ReadGreenBoxSearch(const YAML::Node& search, const std::string& file, GreenBoxTrialOptions& o) {
  const std::string at = file + ": search";
  planner::SearchOptionsSchema().Read(search, o.search, at, {"sensor_order"});
  SEEKSIM_THROW_UNLESS(o.search.min_prob < o.search.max_prob,
                       at << ": min_prob = " << o.search.min_prob << " must be below max_prob = " << o.search.max_prob);
  o.view.ordered_sensors = yaml::BooleanOr(search, "sensor_order", o.view.ordered_sensors, at);
}

GreenBoxTrialOptions GreenBoxScenarioFromYaml(const YAML::Node& root, const std::string& file) {
  return ParseScenario(root, file, ParseGreenBox);
}

GreenBoxTrialOptions LoadGreenBoxScenario(const std::string& name_or_path) {
  const ScenarioFile f = OpenScenario(name_or_path, "green_box");
  GreenBoxTrialOptions o = GreenBoxScenarioFromYaml(f.root, f.file);
  o.scenario = f.name;
  return o;
}

}  // namespace seeksim::scenarios
