#include "scenarios/experiments/target_scene_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "detector/graph/template_graph.h"
#include "scenarios/experiments/scene_catalog.h"
#include "sim/check.h"
#include "sim/yaml_fields.h"

namespace seeksim::scenarios {

TargetSceneFile LoadTargetSceneFile(const std::string& path) {
  const YAML::Node root = yaml::LoadFile(path);
  const std::string& w = path;
  yaml::CheckKeys(root, {"target", "scene", "instances", "remove", "place", "look", "eye_jitter"}, w);
  TargetSceneFile f;
  f.file = path;
  f.target = yaml::String(root, "target", w);
  f.scene = yaml::String(root, "scene", w);
  f.instances = yaml::Strings(root, "instances", w);
  SEEKSIM_THROW_UNLESS(!f.instances.empty(), w << ": field 'instances' must name at least one body");
  f.remove = yaml::Strings(root, "remove", w);
  const std::string wp = w + ": place";
  SEEKSIM_THROW_UNLESS(root["place"], w << ": field 'place' is missing");
  yaml::CheckKeys(root["place"], {"x", "y", "yaw_deg"}, wp);
  f.x = yaml::Range(root["place"], "x", wp);
  f.y = yaml::Range(root["place"], "y", wp);
  f.yaw_deg = yaml::Range(root["place"], "yaw_deg", wp);
  SEEKSIM_THROW_UNLESS(f.yaw_deg.first >= -180 && f.yaw_deg.second <= 180,
                       wp << ": field 'yaw_deg' = [" << f.yaw_deg.first << ", " << f.yaw_deg.second << "] must lie in [-180, 180]");
  if (root["look"]) f.look = yaml::Vector3(root, "look", w);
  if (root["eye_jitter"]) {
    f.eye_jitter = yaml::Vector3(root, "eye_jitter", w);
    SEEKSIM_THROW_UNLESS(f.eye_jitter.minCoeff() >= 0 && f.eye_jitter.maxCoeff() <= 0.5,
                         w << ": field 'eye_jitter' must lie in [0, 0.5] m on each axis");
  }
  return f;
}

std::string TargetSceneFilePath(const std::string& target) { return ModelsDirectory() + "/targets/" + target + ".yaml"; }

TargetSceneFile LoadShippedTargetSceneFile(const std::string& target) {
  const std::string path = TargetSceneFilePath(target);
  if (!std::filesystem::is_regular_file(path)) {
    std::string known;
    for (const std::string& n : TargetSceneNames()) known += (known.empty() ? "" : ", ") + n;
    SEEKSIM_THROW("target '" << target << "' has no scene to draw frames from (" << known << "; or add a target scene file "
                             << path << ")");
  }
  TargetSceneFile f = LoadTargetSceneFile(path);
  SEEKSIM_THROW_UNLESS(f.target == target, path << ": field 'target' = '" << f.target << "' must be the file's name, '"
                                                << target << "'");
  return f;
}

std::string TemplatePlacer(const std::string& target) {
  return detector::graph::TargetTemplates::Load(detector::graph::ShippedTemplatePath(target)).placer;
}

std::vector<std::string> TargetSceneNames() {
  // The targets placed by code of their own (their templates name a placer), then those with a scene file.
  std::vector<std::string> coded, files;
  for (const std::string& t : detector::graph::ShippedTargets()) {
    if (!TemplatePlacer(t).empty()) {
      coded.push_back(t);
    } else if (std::filesystem::is_regular_file(TargetSceneFilePath(t))) {
      files.push_back(t);
    }
  }
  coded.insert(coded.end(), files.begin(), files.end());
  return coded;
}

}  // namespace seeksim::scenarios
