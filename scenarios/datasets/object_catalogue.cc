#include "scenarios/datasets/object_catalogue.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "sim/check.h"
#include "sim/yaml_fields.h"

namespace seeksim::scenarios {

std::string CatalogueEntry::name() const {
  if (scale == 1) return body;
  char s[32];
  std::snprintf(s, sizeof s, "@%.2f", scale);
  return body + s;
}

ObjectCatalogue ObjectCatalogue::Load(const std::string& path) {
  const YAML::Node root = yaml::LoadFile(path);
  SEEKSIM_THROW_UNLESS(root.IsMap(), path << ": the catalogue must be a map with 'robots' and 'objects'");
  yaml::CheckKeys(root, {"robots", "objects"}, path);
  ObjectCatalogue c;
  c.robots = yaml::Strings(root, "robots", path);
  SEEKSIM_THROW_UNLESS(root["objects"] && root["objects"].IsSequence(), path << ": field 'objects' must be a list");
  std::set<int> ids;
  for (size_t k = 0; k < root["objects"].size(); ++k) {
    const YAML::Node& o = root["objects"][k];
    const std::string where = path + ": objects[" + std::to_string(k) + "]";
    SEEKSIM_THROW_UNLESS(o.IsMap(), where << ": must be a map {id, body, scale}");
    yaml::CheckKeys(o, {"id", "body", "scale"}, where);
    CatalogueEntry e;
    e.id = yaml::IntegerIn(o, "id", 1, 999999, where);
    e.body = yaml::String(o, "body", where);
    e.scale = yaml::NumberOr(o, "scale", 1.0, 1e-3, 10, where);
    SEEKSIM_THROW_UNLESS(ids.insert(e.id).second, where << ": id " << e.id << " is given twice");
    SEEKSIM_THROW_UNLESS(!c.Find(e.body, e.scale), where << ": " << e.body << " at scale " << e.scale << " is given twice");
    SEEKSIM_THROW_UNLESS(!c.IsRobot(e.body), where << ": " << e.body << " is listed as a robot");
    c.objects.push_back(e);
  }
  std::sort(c.objects.begin(), c.objects.end(), [](const CatalogueEntry& a, const CatalogueEntry& b) { return a.id < b.id; });
  return c;
}

std::string ObjectCatalogue::DefaultPath() { return std::string(SEEKSIM_MODELS_DIR) + "/catalogue.yaml"; }

const ObjectCatalogue& ObjectCatalogue::Default() {
  static const ObjectCatalogue catalogue = Load(DefaultPath());
  return catalogue;
}

const CatalogueEntry* ObjectCatalogue::Find(const std::string& body, double scale) const {
  for (const CatalogueEntry& e : objects) {
    if (e.body == body && std::abs(e.scale - scale) < 1e-6) return &e;
  }
  return nullptr;
}

std::vector<const CatalogueEntry*> ObjectCatalogue::OfBody(const std::string& body) const {
  std::vector<const CatalogueEntry*> out;
  for (const CatalogueEntry& e : objects) {
    if (e.body == body) out.push_back(&e);
  }
  return out;
}

bool ObjectCatalogue::IsRobot(const std::string& body) const {
  return std::find(robots.begin(), robots.end(), body) != robots.end();
}

}  // namespace seeksim::scenarios
