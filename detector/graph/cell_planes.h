#pragma once
// Plane extraction in the class of CAPE (Proença and Gao, "Fast cylinder and
// plane extraction from depth cameras for visual odometry", IROS 2018; issue
// 42), the segmentation's `cells` backend beside PCL's
// OrganizedMultiPlaneSegmentation (plane_segmentation.h):
//   1. the organized cloud in square cells, each cell's plane fitted from its
//      points' running sums (centroid and scatter, the normal the scatter's
//      least eigenvector); a cell is planar where most of its pixels are valid,
//      its points lie within a few sensor sigmas of the fit, the sigma
//      depth-adaptive (sigma(z) = c + q z^2, as the Kinect-class sensors), and
//      its plane faces the camera (a cell across a depth edge fits a plane
//      along the line of sight);
//   2. region growing over the cell graph from the flattest cells: a
//      neighbour joins where its normal is within the angular threshold of
//      the region's and its centroid within the depth-adaptive distance of
//      the region's plane, the region's plane refitted from the summed sums;
//   3. adjacent regions of one plane joined (union-find), and so are coplanar
//      regions that something in front of their plane splits (a table under
//      the objects on it): along the image line between their centroids no
//      pixel lies behind the plane (a gap, such as the recess between two
//      drawer fronts, keeps them apart);
//   4. pixel-level refinement: each valid pixel takes the plane, among its
//      cell's and the eight neighbouring cells' regions, that it lies
//      nearest to within the distance; so region borders follow the
//      surfaces' edges to the pixel, not the cells'. Then, in a few passes,
//      the pixels left try the planes their neighbouring cells' pixels took,
//      so a surface thinner than a cell follows its plane.
// Regions of fewer than `min_inliers` pixels are dropped. The frame is in the
// camera's optical frame (depth is z), as SegmentPlanes gives it.

#include "detector/graph/plane_segmentation.h"

namespace seeksim::detector::graph {

// The planes of `frame` (smoothed, on the segmented grid) by cells, with `options`' angular and
// distance thresholds, minimum size and `cells` settings.
PlaneSegments SegmentWithCells(const sim::SensorFrame& frame, const SegmentationOptions& options);

}  // namespace seeksim::detector::graph
