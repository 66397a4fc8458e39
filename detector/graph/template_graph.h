#pragma once
// A target's template graphs (seed 000 section IV), loaded from YAML:
//
//   target: handle_drawer
//   nodes:                       # V_T: every template node, by id
//     top:   {constraints: [{type: size, length: [0.3, 0.7], width: [0.25, 0.6]}, ...]}
//     front: {constraints: [...]}
//   edges:                       # E_T: template edges and their constraints
//     - {nodes: [top, front], constraints: [{type: pairwise_vertical, max_angle_deg: 15}, ...]}
//   templates:                   # the graphs G_i; a node id used by several shares its index
//     - {name: top_front, nodes: [top, front], edges: [[top, front]]}
//
// The constraint set F is every node and edge constraint, in file order;
// each is named "type(node)" or "type(a,b)" ("#2", "#3" for repeats).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "detector/graph/constraint.h"

namespace seeksim::detector::graph {

struct TemplateConstraint {
  std::string name;                       // e.g. "size(top)"
  std::unique_ptr<Constraint> constraint;
  int node = -1;                          // node constraint: its template node
  int edge_a = -1, edge_b = -1;           // edge constraint: its template nodes (ordered)
  bool is_edge() const { return edge_a >= 0; }
};

struct TemplateEdge {
  int a = -1, b = -1;
};

struct TemplateGraph {
  std::string name;
  std::vector<int> nodes;                 // indices into TargetTemplates::node_ids
  std::vector<TemplateEdge> edges;
};

class TargetTemplates {
 public:
  // Throws naming the file and the field of anything missing or malformed.
  static TargetTemplates Load(const std::string& path);
  static TargetTemplates Parse(const std::string& yaml, const std::string& source);

  std::string target;
  // How a match becomes a detection (target_describer.h): drawer | pointing_hand | surfaces.
  std::string describer = "surfaces";
  // How a simulated scene places the target for datasets and trials (scenarios/setup/target_placer.h):
  // empty, the target's scene file models/targets/TARGET.yaml places it.
  std::string placer;
  // The paper's figures for this target, where seed 000 gives them (for comparison only): its name
  // in Table III and the Random / Sampling / Algorithm 2 / Optimal ms and Algorithm 2's runs.
  struct PaperFigures {
    std::string name;
    std::vector<double> table3_ms;
    int table3_greedy_runs = 0;
  };
  std::optional<PaperFigures> paper;
  std::vector<std::string> node_ids;      // V_T
  std::vector<TemplateConstraint> constraints;  // F
  std::vector<TemplateGraph> templates;
  int node_index(const std::string& id) const;  // -1 if unknown
};

// Path of a shipped template file: detector/graph/templates/NAME.yaml.
std::string ShippedTemplatePath(const std::string& name);
// The shipped targets' names, sorted.
std::vector<std::string> ShippedTargets();
// A `--target` argument: a path (it holds '/' or ends in .yaml) is returned as given; a name must be
// a shipped target, otherwise the error lists them.
std::string TemplatePath(const std::string& name_or_path);

}  // namespace seeksim::detector::graph
