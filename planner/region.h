#pragma once
// Rectangular regions of the floor workspace (seed 001 section 5.1): the
// initial rows x cols split, the split of a region into 4 with overlapping
// margins, and a region's footprint in an image.

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <vector>

#include "detector/fusion/image_region.h"
#include "sim/camera_model.h"

namespace seeksim::planner {

struct Region {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // base frame x, y (m)
  Eigen::Vector2d half = Eigen::Vector2d::Zero();  // half extents along base x and y (m), margins included
  int depth = 1;             // 1 = from the initial split
  double probability = 0;    // queue priority: prior share or posterior from the parent's image
  int id = -1;
  int parent = -1;
  double max_half() const { return half.maxCoeff(); }
  bool Contains(const Eigen::Vector2d& p) const {
    return std::abs(p.x() - centre.x()) <= half.x() && std::abs(p.y() - centre.y()) <= half.y();
  }
};

struct Workspace {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double side = 1.14;   // m, seed 001's square
  double floor_z = 0;   // m
};

// The initial split: `rows` along base y by `cols` along base x, tiling the
// workspace, each region with prior / (rows * cols) (Algorithm 1, line 2).
std::vector<Region> InitialSplit(const Workspace& workspace, int rows, int cols, double prior);
// The 4 quadrants of `parent`, each grown by `margin` (a fraction of its half side)
// so that neighbours overlap; depth + 1, probability 0 (the caller tags them).
std::vector<Region> Split(const Region& parent, double margin);

// The optical-frame camera pose `height` above (x, y) on the floor at
// floor_z, looking straight down (image right = world -y, image down = world -x).
Eigen::Isometry3d LookDownPose(const Eigen::Vector2d& centre, double height, double floor_z);

// The region's floor rectangle as seen in an image taken at X_BC with
// intrinsics K: its projected corners (empty if a corner is behind the
// camera), and as catchment the rectangle grown by `catch_margin` metres.
detector::fusion::ImageRegion RegionRoi(const Region& region, double floor_z, const sim::CameraIntrinsics& K,
                                        const Eigen::Isometry3d& X_BC, double catch_margin = 0);

}  // namespace seeksim::planner
