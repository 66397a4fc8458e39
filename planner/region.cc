#include "planner/region.h"

#include <cmath>

#include "sim/check.h"

namespace seeksim::planner {

std::vector<Region> InitialSplit(const Workspace& w, int rows, int cols, double prior) {
  SEEKSIM_THROW_UNLESS(rows >= 1 && cols >= 1 && w.side > 0 && std::isfinite(w.side),
                       "InitialSplit: " << rows << " x " << cols << ", side = " << w.side);
  SEEKSIM_THROW_UNLESS(prior > 0 && prior <= 1, "InitialSplit: prior " << prior << " must be in (0, 1]");
  std::vector<Region> regions;
  const Eigen::Vector2d cell(w.side / cols, w.side / rows);
  // Row by row along +x (a row is one band of y), each row along +y.
  for (int i = 0; i < cols; ++i) {
    for (int j = 0; j < rows; ++j) {
      Region r;
      r.centre = w.centre + Eigen::Vector2d(-w.side / 2 + cell.x() * (i + 0.5), -w.side / 2 + cell.y() * (j + 0.5));
      r.half = cell / 2;
      r.depth = 1;
      r.probability = prior / (rows * cols);
      regions.push_back(r);
    }
  }
  return regions;
}

std::vector<Region> Split(const Region& parent, double margin) {
  SEEKSIM_THROW_UNLESS(margin >= 0 && margin < 1, "Split: margin " << margin << " must be in [0, 1)");
  std::vector<Region> children;
  const Eigen::Vector2d q = parent.half / 2;
  for (const Eigen::Vector2d& d : {Eigen::Vector2d(-1, -1), Eigen::Vector2d(-1, 1), Eigen::Vector2d(1, -1), Eigen::Vector2d(1, 1)}) {
    Region c;
    c.centre = parent.centre + q.cwiseProduct(d);
    c.half = q * (1 + margin);
    c.depth = parent.depth + 1;
    c.parent = parent.id;
    children.push_back(c);
  }
  return children;
}

Eigen::Isometry3d LookDownPose(const Eigen::Vector2d& centre, double height, double floor_z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(centre.x(), centre.y(), floor_z + height);
  X.linear() << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  return X;
}

namespace {
// The floor rectangle centred at `centre` with half sides `half`, projected (empty if a corner is behind the camera).
std::vector<cv::Point> FloorRectangle(const Eigen::Vector2d& centre, const Eigen::Vector2d& half, double floor_z,
                                      const sim::CameraIntrinsics& K, const Eigen::Isometry3d& X_CB) {
  std::vector<cv::Point> polygon;
  // Corners in order around the rectangle.
  const double sx[] = {-1, 1, 1, -1}, sy[] = {-1, -1, 1, 1};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p_B(centre.x() + sx[i] * half.x(), centre.y() + sy[i] * half.y(), floor_z);
    const auto uv = K.Project(X_CB * p_B);
    if (!uv) return {};
    polygon.emplace_back(static_cast<int>(std::lround(uv->x())), static_cast<int>(std::lround(uv->y())));
  }
  return polygon;
}
}  // namespace

detector::fusion::ImageRegion RegionRoi(const Region& region, double floor_z, const sim::CameraIntrinsics& K,
                                        const Eigen::Isometry3d& X_BC, double catch_margin) {
  const Eigen::Isometry3d X_CB = X_BC.inverse();
  std::vector<cv::Point> polygon = FloorRectangle(region.centre, region.half, floor_z, K, X_CB);
  if (polygon.empty()) return {};
  detector::fusion::ImageRegion roi = detector::fusion::ImageRegion::FromPolygon(std::move(polygon), cv::Size(K.width, K.height));
  if (catch_margin > 0) {
    roi.catchment = FloorRectangle(region.centre, region.half + Eigen::Vector2d::Constant(catch_margin), floor_z, K, X_CB);
  }
  return roi;
}

}  // namespace seeksim::planner
