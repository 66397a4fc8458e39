#pragma once
// The object catalogue (models/catalogue.yaml): one BOP obj_id per rigid object of every seeksim
// scene, so that an obj_id means the same object in every dataset. An entry is a rigid link
// (sim/rigid_links.h) named by its first body, at a uniform scale of its geometry.

#include <string>
#include <vector>

namespace seeksim::scenarios {

struct CatalogueEntry {
  int id = 0;
  std::string body;
  double scale = 1;
  // "body" at scale 1, "body@1.05" otherwise: objects.json's name.
  std::string name() const;
};

struct ObjectCatalogue {
  std::vector<CatalogueEntry> objects;  // by id
  std::vector<std::string> robots;      // top-level bodies not annotated

  // Reads and checks a catalogue: unique whole ids >= 1, unique (body, scale), scales in (0, 10].
  // Throws naming the file, entry and field.
  static ObjectCatalogue Load(const std::string& path);
  // models/catalogue.yaml of this source tree.
  static const ObjectCatalogue& Default();
  static std::string DefaultPath();
  // The entry of `body` at `scale` (within 1e-6), or nullptr.
  const CatalogueEntry* Find(const std::string& body, double scale) const;
  // Every entry of `body`, by id.
  std::vector<const CatalogueEntry*> OfBody(const std::string& body) const;
  bool IsRobot(const std::string& body) const;
};

}  // namespace seeksim::scenarios
