#pragma once
// Hand_shape (seed 000 Table II): the outline of a surface matches a
// pointing hand's. The surface's image contour is lifted onto its own plane
// (each contour pixel's 3D point in the surface's principal axes), so the
// outline is metric and free of perspective. It is compared with the
// template's reference outline by their overlap: both are moved to their
// area centroids and turned to their principal axes (cv::moments), and the
// intersection over union of the two, rasterized at 2 mm, is taken at the
// best of a few turns (±10°) and then shifts (±5 mm) of the reference
// around that alignment, for the best of the four flips (a left or a right
// hand, pointing either way): a rounder palm turns the principal axes. The
// overlap keeps the size (a hand is not a board scaled down) and forgives a
// ragged outline, a thin finger a pixel narrower, or a finger tip lost to
// dropout, where moment invariants of the outline (cv::matchShapes) do not.
// A surface must also be concave (solidity, area over its hull's area).
//
//   {type: hand_shape, outline: [[x, y], ...], min_overlap: 0.65, max_solidity: 0.85}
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
    double overlap = 0;   // IoU with the reference, principal axes aligned, best of the four flips (0 without an outline)
    double solidity = 1;
  };
  ShapeMeasure Measure(const SceneGraph& graph, const SurfaceNode& node) const;

 protected:
  bool DoCheckNode(const SceneGraph& graph, const SurfaceNode& node) const override {
    const ShapeMeasure m = Measure(graph, node);
    return m.overlap >= min_overlap_ && m.solidity <= max_solidity_;
  }

 private:
  std::vector<cv::Point2f> outline_;
  double min_overlap_, max_solidity_;
};

// The surface's outer contour in its own plane: (along axis1, along axis2)
// of each contour pixel's point, metres. Pixels without a point are skipped;
// `pixels`, when given, gets the contour pixel of each outline point.
std::vector<cv::Point2f> PlanarOutline(const SceneGraph& graph, const SurfaceNode& node,
                                       std::vector<cv::Point>* pixels = nullptr);

}  // namespace seeksim::detector::graph
