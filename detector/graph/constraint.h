#pragma once
// One constraint of a template graph (seed 000 Tables I and II), built from
// its YAML entry. Node constraints test one scene surface; edge constraints
// test an ordered pair (the first surface plays the edge's first template
// node). Each kind is a class; the factory names the file and field of any
// bad or missing parameter.

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>

#include "detector/graph/scene_graph.h"

namespace seeksim::detector::graph {

class Constraint {
 public:
  enum class Kind { kNode, kEdge };
  virtual ~Constraint() = default;

  // The kind's name as in the template file ("size", "has_handle", ...).
  virtual std::string type() const = 0;
  virtual Kind kind() const = 0;
  // The features (feature:: flags) the check reads of each surface it tests, and for an edge
  // constraint whether it reads the pair's adjacency: the graph computes exactly these first.
  virtual unsigned node_features() const = 0;
  virtual bool reads_adjacency() const { return false; }
  bool Check(const SceneGraph& graph, int s) const { return DoCheckNode(graph, graph.node(s, node_features())); }
  bool Check(const SceneGraph& graph, int s, int t) const {
    const SurfaceNode& a = graph.node(s, node_features());
    const SurfaceNode& b = graph.node(t, node_features());
    return DoCheckEdge(graph, a, b, reads_adjacency() ? graph.edge(s, t) : SurfaceEdge{s, t});
  }

 protected:
  virtual bool DoCheckNode(const SceneGraph&, const SurfaceNode&) const { return true; }
  virtual bool DoCheckEdge(const SceneGraph&, const SurfaceNode&, const SurfaceNode&, const SurfaceEdge&) const {
    return true;
  }
};

// Builds a constraint from `entry` (a map with `type` and its parameters).
// `where` names the file and field for errors, e.g. "handle_drawer.yaml: templates[0].nodes[1].constraints[2]".
std::unique_ptr<Constraint> MakeConstraint(const YAML::Node& entry, const std::string& where);

}  // namespace seeksim::detector::graph
