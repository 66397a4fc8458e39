#pragma once
// Over-segmentation of an organized RGB-D frame into planar surfaces (seed
// 000 section VI.B): normals by PCL's IntegralImageNormalEstimation with
// depth-dependent smoothing, planes by OrganizedMultiPlaneSegmentation, in
// the camera frame (where depth is z, as the depth-adaptive thresholds
// assume); the caller transforms to the base frame.
//
// OpenCV's rgbd plane segmentation (cv::rgbd::RgbdPlane) and CAPE-class
// cells (cell_planes.h) are the other methods; `seeksim bench detect
// --method opencv|cells` measures them against PCL's.

#include <opencv2/core.hpp>
#include <vector>

#include "sim/rgbd_frame.h"

namespace seeksim::detector::graph {

enum class SegmentationMethod { kPcl, kOpenCv, kCells };

// The cells backend's own settings (cell_planes.h).
struct CellPlaneOptions {
  int cell_px = 10;                 // a cell's side, pixels of the segmented grid (20 full pixels at 640 wide, as CAPE's)
  double min_valid_fraction = 0.6;  // of a cell's pixels with depth, for it to be fitted
  double sigma_c = 0.002;           // m: the sensor's depth sigma(z) = sigma_c + sigma_q z^2
  double sigma_q = 0.0015;          // 1/m
  double planar_sigmas = 3;         // a cell is planar within this many sigmas rms; and points within this many belong
  double max_incidence_deg = 80;    // and where its plane's normal is within this of its line of sight
  // The depth smoothing before the cells (SegmentationOptions::bilateral_diameter's, for this backend):
  // a cell's fit averages its hundred points, so a narrower filter than the per-pixel normals need
  // serves (bench segment: 3 px keeps 5 px's planes, coverage and table IoU within 0.006, in 0.5 ms less).
  int bilateral_diameter = 3;
  // Passes in which the pixels left without a plane try the planes their neighbouring cells' pixels
  // took (cell_planes.h, step 4): each reaches one cell further along a surface thinner than a cell.
  int refine_passes = 3;
  void Validate() const;
};

struct SegmentationOptions {
  // kPcl: IntegralImageNormalEstimation + OrganizedMultiPlaneSegmentation.
  // kOpenCv: cv::rgbd::RgbdNormals (FALS) + cv::rgbd::RgbdPlane with the
  // depth-dependent sensor error a z^2 (the Xtion model's quadratic).
  // kCells: CAPE-class cells, region growing over them and pixel refinement (cell_planes.h).
  SegmentationMethod method = SegmentationMethod::kPcl;
  CellPlaneOptions cells;
  int min_inliers = 300;               // pixels per plane
  double angular_threshold_deg = 8.0;  // normals within this of the plane's
  double distance_threshold = 0.015;   // m, point to plane
  // Edge-preserving depth smoothing before normals (cv::bilateralFilter):
  // sensor noise of a few mm per pixel otherwise scatters the normals of
  // palm-sized surfaces past the angular threshold. 0 = off.
  int bilateral_diameter = 5;          // pixels of the segmented (downsampled) image
  double bilateral_sigma_depth = 0.03; // m: depth differences well above this are edges, not smoothed over
  double max_curvature = 0.001;        // kPcl: points with a larger surface curvature start no plane
  double max_depth_change = 0.02;      // normal estimation: relative depth change at edges
  double normal_smoothing = 20.0;      // pixels, scaled with depth
  // Adjacent planes are merged when their normals are within merge_angle_deg and each one's centroid
  // lies within the (depth-scaled) distance threshold of the other's plane, and they touch along at
  // least merge_min_contact pixels of the segmented grid with no gap between them: a table top or a
  // cabinet side that PCL's region growing broke at a band of noisy normals. 0 = no merging. Fronts
  // with a gap between them (drawers in a cabinet) never touch, so they stay apart.
  double merge_angle_deg = 0;
  int merge_min_contact = 8;
  // PCL's region growing follows normals that the smoothing bends round a concave crease (a floor
  // meeting a wall or a cabinet's front), chains the two surfaces into one region and then refuses
  // it as too curved: both are lost. With this on, every smooth piece the planes left (as
  // ClusterRemainder finds it) is split by RANSAC (PCL's SACSegmentation, the distance threshold
  // scaled with depth) into planes of at least min_inliers pixels, each one image-connected piece.
  bool split_remainder = false;
  // Normals are estimated in this many bands of rows at once; any count gives the same normals.
  // 0 = one band per OpenCV thread.
  int normal_bands = 0;
  // The scene graph is built on every `downsample`-th pixel in each direction
  // (surfaces are decimetres across; a 640x480 frame gives 320x240 points).
  int downsample = 2;
  // downsample, min_inliers and normal_smoothing are pixels of a frame `reference_width` wide. A
  // frame of another width gets them scaled (ForWidth), so that the grid, the smallest plane and the
  // smoothing cover the same share of the view at any resolution: a 320x240 frame is segmented on
  // every pixel, a 1280x960 one on every fourth, both on a grid of 320x240 like a 640x480 frame.
  // 0 = they are pixels of the frame itself.
  int reference_width = 640;
  void Validate() const;
  // These options for a frame `width` pixels wide, as pixels of that frame (reference_width 0):
  // downsample scaled and rounded (in [1, 8]), min_inliers scaled by the square of the ratio,
  // normal_smoothing by the ratio. Options with reference_width 0 come back as they are.
  SegmentationOptions ForWidth(int width) const;
  // These options as they apply on the downsampled grid: min_inliers and
  // normal_smoothing are given in full-resolution pixels and are scaled down.
  SegmentationOptions OnDownsampledGrid() const;
};

struct PlaneSegments {
  cv::Mat labels;  // CV_32SC1, plane index, -1 = no plane
  int count = 0;
};

// Throws on an empty frame or invalid options.
PlaneSegments SegmentPlanes(const sim::SensorFrame& frame, const SegmentationOptions& options = {});

// The valid points no plane holds, grouped into smooth connected pieces (PCL's
// OrganizedConnectedComponentSegmentation with a depth-dependent EuclideanClusterComparator):
// objects, people and clutter that are not planar. Labels are numbered after the planes' (a cluster
// label is planes.count + i); pieces of fewer than min_points pixels stay -1.
struct ClusterOptions {
  double distance = 0.01;  // m between neighbouring pixels' points at 1 m depth, growing with z^2
  int min_points = 50;     // pixels of the segmented grid
  void Validate() const;
};
PlaneSegments ClusterRemainder(const sim::SensorFrame& frame, const PlaneSegments& planes, const ClusterOptions& options = {});

}  // namespace seeksim::detector::graph
