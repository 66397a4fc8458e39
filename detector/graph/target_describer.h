#pragma once
// How a target's template matches become detections: a strategy per kind of
// target, named by the template file (`describer:`), so that a new target is a
// template file and, at most, one describer registered here.
//   drawer         a drawer with a handle: box pose, front normal, handle (seed 000 VI.C)
//   pointing_hand  a pointing hand with its arm: fingertip and direction (seed 000 VII)
//   surfaces       any other target (a microwave, a box): one object per group of matches
//                  that share a scene node, as its surfaces

#include <string>
#include <vector>

#include "detector/graph/drawer_detection.h"
#include "detector/graph/matcher.h"
#include "detector/graph/pointing_detection.h"
#include "detector/graph/template_graph.h"

namespace seeksim::detector::graph {

// Detections of one target (the lists of the other describers stay empty).
struct GraphDetections {
  std::string target;
  std::vector<DrawerDetection> drawers;
  std::vector<PointingDetection> pointing;
  // A surfaces target: one object per group of template matches that share a scene node, as its
  // scene nodes (ascending).
  std::vector<std::vector<int>> objects;
  std::vector<int> matched_nodes;   // scene nodes in some detection, ascending
  MatchResult match;                // Algorithm 1's U(s) and check statistics
  size_t count() const { return drawers.size() + pointing.size() + objects.size(); }
};

class TargetDescriber {
 public:
  virtual ~TargetDescriber() = default;
  virtual std::string name() const = 0;
  // Fills the detections of d.match (and their matched_nodes, unsorted).
  virtual void Describe(const TargetTemplates& target, const SceneGraph& graph, GraphDetections& d) const = 0;
  // What a detection locates, as scoring names it: "top" (a drawer's top centre), "fingertip"; empty
  // where a detection is its surfaces alone.
  virtual std::string located_point() const { return ""; }
  // Whether a detection locates a handle too.
  virtual bool locates_handle() const { return false; }
};

// The describer of that name; throws listing the registered ones.
const TargetDescriber& FindTargetDescriber(const std::string& name);
// The registered names, in order: drawer, pointing_hand, surfaces.
std::vector<std::string> TargetDescriberNames();

}  // namespace seeksim::detector::graph
