#pragma once
// The second look (seed 000's detection from more than one view): when a view
// shows no target, the partial scene graph says where to look next. Every
// template node's node constraints are checked on every surface; the most
// promising surface is the one that passes the largest share of some node's
// constraints (at least `min_score`; the larger surface on a tie): a drawer's
// side that lacks only the handle, a top whose front is hidden. The next
// views look at it from elsewhere, at the same height (then `raise` higher)
// and distance (farther where the sensor's minimum range needs it for its
// centre, then for all of it):
//   - head-on first, when it is upright and seen more obliquely than
//     `oblique_deg` (what failed may be what an oblique view hides);
//   - then from the current eye turned about the vertical through it by each
//     of `turns_deg` (its partner faces, around the corner).
// The caller takes the first of `eyes_B` its arm reaches. None when no
// surface is promising: looking again would not help.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "detector/graph/scene_graph.h"
#include "detector/graph/template_graph.h"

namespace seeksim::planner {

struct NextViewOptions {
  double min_score = 0.5;                   // share of a node's constraints the surface must pass
  double oblique_deg = 40;                  // beyond this between its normal and the view: look head-on first
  std::vector<double> turns_deg = {75, -75, 55, -55, 35, -35};
  double min_range = 0.0;                   // the sensor's: no part of the surface may be nearer
  double raise = 0.2;                       // each view also from this much higher (m), after the level one
};

struct NextView {
  int surface = -1;          // the promising surface
  int template_node = -1;    // the node it plays best
  double score = 0;          // the share of that node's constraints it passes
  Eigen::Vector3d look_B = Eigen::Vector3d::Zero();  // its centroid
  std::vector<Eigen::Vector3d> eyes_B;               // in order of preference
};

// The most eyes a plan lists under `options`: head-on and each turn, level and raised, at two distances.
int MaxNextViewEyes(const NextViewOptions& options);

// `eye_B`: where the camera of the view that found nothing was.
std::optional<NextView> PlanNextView(const detector::graph::TargetTemplates& target, const detector::graph::SceneGraph& graph,
                                     const Eigen::Vector3d& eye_B, const NextViewOptions& options = {});

}  // namespace seeksim::planner
