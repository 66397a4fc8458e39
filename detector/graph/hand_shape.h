#pragma once
// Hand_shape (seed 000 Table II): the outline of a surface matches a
// pointing hand's. The surface's image contour is lifted onto its own plane
// (each contour pixel's 3D point in the surface's principal axes), so the
// outline is metric and free of perspective; it is compared with the
// template's reference outline by OpenCV's Hu-moment shape distance
// (cv::matchShapes, CONTOURS_MATCH_I1), which is invariant to position,
// rotation, scale and mirroring (a left or a right hand).
//
//   {type: hand_shape, outline: [[x, y], ...], max_distance: 0.3}
//
// `outline`: the reference polygon in metres (at least 4 points), e.g. the
// back of a hand with the index finger extended.

#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

#include "detector/graph/constraint.h"

namespace seeksim::detector::graph {

class HandShapeConstraint final : public Constraint {
 public:
  HandShapeConstraint(const YAML::Node& entry, const std::string& where);
  std::string type() const override { return "hand_shape"; }
  Kind kind() const override { return Kind::kNode; }
  unsigned node_features() const override { return feature::kPlane | feature::kContour; }
  struct ShapeMeasure {
    double distance = INFINITY;  // Hu-moment distance to the reference (infinite without an outline)
    double solidity = 1;
  };
  ShapeMeasure Measure(const SceneGraph& graph, const SurfaceNode& node) const;

 protected:
  bool DoCheckNode(const SceneGraph& graph, const SurfaceNode& node) const override {
    const ShapeMeasure m = Measure(graph, node);
    return m.distance <= max_distance_ && m.solidity <= max_solidity_;
  }

 private:
  std::vector<cv::Point2f> outline_;
  double max_distance_, max_solidity_;
};

// The surface's outer contour in its own plane: (along axis1, along axis2)
// of each contour pixel's point, metres. Pixels without a point are skipped.
std::vector<cv::Point2f> PlanarOutline(const SceneGraph& graph, const SurfaceNode& node);

}  // namespace seeksim::detector::graph
