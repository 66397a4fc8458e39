#include "detector/graph/target_describer.h"

#include <algorithm>
#include <memory>

#include "sim/check.h"

namespace seeksim::detector::graph {
namespace {

class DrawerDescriber final : public TargetDescriber {
 public:
  std::string name() const override { return "drawer"; }
  void Describe(const TargetTemplates& target, const SceneGraph& graph, GraphDetections& d) const override {
    d.drawers = DescribeDrawers(target, graph, d.match);
    for (const DrawerDetection& x : d.drawers) d.matched_nodes.insert(d.matched_nodes.end(), {x.top, x.front});
  }
  std::string located_point() const override { return "top"; }
  bool locates_handle() const override { return true; }
};

class PointingHandDescriber final : public TargetDescriber {
 public:
  std::string name() const override { return "pointing_hand"; }
  void Describe(const TargetTemplates& target, const SceneGraph& graph, GraphDetections& d) const override {
    d.pointing = DescribePointing(target, graph, d.match);
    for (const PointingDetection& x : d.pointing) d.matched_nodes.insert(d.matched_nodes.end(), {x.arm, x.hand});
  }
  std::string located_point() const override { return "fingertip"; }
};

class SurfacesDescriber final : public TargetDescriber {
 public:
  std::string name() const override { return "surfaces"; }
  void Describe(const TargetTemplates&, const SceneGraph& graph, GraphDetections& d) const override {
    // Matches sharing a surface are one object.
    std::vector<int> group(graph.size(), -1);
    for (const TemplateMatch& m : d.match.matches) {
      int into = -1;
      for (int s : m.scene_nodes) {
        if (group[s] >= 0 && into < 0) into = group[s];
      }
      if (into < 0) {
        into = static_cast<int>(d.objects.size());
        d.objects.emplace_back();
      }
      for (int s : m.scene_nodes) {
        if (group[s] >= 0 && group[s] != into) {  // joins two objects: move the other's nodes in
          const int other = group[s];
          for (int t : d.objects[other]) group[t] = into;
          d.objects[into].insert(d.objects[into].end(), d.objects[other].begin(), d.objects[other].end());
          d.objects[other].clear();
        }
        if (group[s] != into) {
          group[s] = into;
          d.objects[into].push_back(s);
        }
      }
    }
    d.objects.erase(std::remove_if(d.objects.begin(), d.objects.end(), [](const std::vector<int>& o) { return o.empty(); }),
                    d.objects.end());
    for (std::vector<int>& o : d.objects) std::sort(o.begin(), o.end());
    for (int s = 0; s < graph.size(); ++s) {
      if (d.match.candidates[s] != 0) d.matched_nodes.push_back(s);
    }
  }
};

const std::vector<std::unique_ptr<TargetDescriber>>& Describers() {
  static const std::vector<std::unique_ptr<TargetDescriber>> describers = [] {
    std::vector<std::unique_ptr<TargetDescriber>> d;
    d.push_back(std::make_unique<DrawerDescriber>());
    d.push_back(std::make_unique<PointingHandDescriber>());
    d.push_back(std::make_unique<SurfacesDescriber>());
    return d;
  }();
  return describers;
}

}  // namespace

const TargetDescriber& FindTargetDescriber(const std::string& name) {
  for (const auto& d : Describers()) {
    if (d->name() == name) return *d;
  }
  std::string names;
  for (const std::string& n : TargetDescriberNames()) names += (names.empty() ? "" : ", ") + n;
  SEEKSIM_THROW("describer '" << name << "' is not registered (" << names << ")");
}

std::vector<std::string> TargetDescriberNames() {
  std::vector<std::string> names;
  for (const auto& d : Describers()) names.push_back(d->name());
  return names;
}

}  // namespace seeksim::detector::graph
