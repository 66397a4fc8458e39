#include "detector/graph/up_direction.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sim/check.h"

namespace seeksim::detector::graph {
namespace {

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / M_PI;
}

}  // namespace

void UpOptions::Validate() const {
  SEEKSIM_THROW_UNLESS(min_fraction >= 0 && min_fraction <= 1, "up.min_fraction = " << ExactNumber(min_fraction) << " must be in [0, 1]");
  SEEKSIM_THROW_UNLESS(max_angle_deg > 0 && max_angle_deg <= 90, "up.max_angle_deg = " << ExactNumber(max_angle_deg) << " must be in (0, 90]");
  SEEKSIM_THROW_UNLESS(min_length >= 0 && min_width >= 0, "up.min_length and up.min_width must be >= 0");
  SEEKSIM_THROW_UNLESS(parallel_deg >= 0 && parallel_deg < 45, "up.parallel_deg = " << ExactNumber(parallel_deg) << " must be in [0, 45)");
}

Eigen::Isometry3d BaseFromUp(const Eigen::Vector3d& up_C, double height) {
  const Eigen::Vector3d z = up_C.normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ().dot(z) * z;  // the view direction, levelled
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(z) * z;  // looking straight down
  x.normalize();
  Eigen::Matrix3d R_CB;  // base axes in the camera frame
  R_CB.col(0) = x;
  R_CB.col(1) = z.cross(x);
  R_CB.col(2) = z;
  Eigen::Isometry3d X_CB = Eigen::Isometry3d::Identity();
  X_CB.linear() = R_CB;
  X_CB.translation() = -height * z;  // the base origin: on the plane, straight below the camera
  return X_CB.inverse();
}

UpEstimate EstimateUp(const SceneGraph& graph, const UpOptions& o) {
  o.Validate();
  const Eigen::Vector3d camera_up = -Eigen::Vector3d::UnitY();
  const cv::Mat& points = graph.points_B();
  int valid = 0;
  for (int r = 0; r < points.rows; ++r) {
    for (int c = 0; c < points.cols; ++c) valid += std::isfinite(points.at<cv::Vec3f>(r, c)[2]) ? 1 : 0;
  }
  // Candidate planes: normals (towards the camera) within max_angle of the camera's up.
  std::vector<int> candidates;
  for (const SurfaceNode& n : graph.nodes()) {
    if (AngleDeg(n.normal_B, camera_up) <= o.max_angle_deg) candidates.push_back(n.id);
  }
  UpEstimate best;
  best.X_BC = BaseFromUp(best.up_C, 0);
  double best_angle = 1e9;
  for (int seed : candidates) {
    const SurfaceNode& s = graph.nodes()[seed];
    // The group of planes parallel to `seed`: pixel-weighted mean normal, and the lowest plane.
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    size_t pixels = 0;
    int lowest = seed;
    double lowest_height = -1;
    bool large = false;
    for (int other : candidates) {
      const SurfaceNode& t = graph.nodes()[other];
      if (AngleDeg(t.normal_B, s.normal_B) > o.parallel_deg) continue;
      sum += static_cast<double>(t.pixels.size()) * t.normal_B;
      pixels += t.pixels.size();
      large = large || (t.extent1 >= o.min_length && t.extent2 >= o.min_width);
      const double height = -t.centroid_B.dot(s.normal_B);  // the camera's height above t's plane
      if (height > lowest_height) {
        lowest_height = height;
        lowest = other;
      }
    }
    const double fraction = valid > 0 ? static_cast<double>(pixels) / valid : 0;
    if (fraction < o.min_fraction || !large) continue;
    const Eigen::Vector3d up = sum.normalized();
    const double angle = AngleDeg(up, camera_up);
    if (angle < best_angle) {
      best_angle = angle;
      best.from_plane = true;
      best.up_C = up;
      best.plane = lowest;
      best.fraction = fraction;
      best.camera_up_angle_deg = angle;
      best.height = -graph.nodes()[lowest].centroid_B.dot(up);
    }
  }
  if (best.from_plane) best.X_BC = BaseFromUp(best.up_C, best.height);
  return best;
}

std::string UpEstimate::Describe() const {
  char line[256];
  if (!from_plane) {
    std::snprintf(line, sizeof line, "up: no floor or table plane found; the camera is taken to be level, base at the camera");
  } else {
    std::snprintf(line, sizeof line,
                  "up: plane %d (its parallel group holds %.0f%% of the valid points), %.1f deg from the camera's up; "
                  "camera %.3f m above it",
                  plane, 100 * fraction, camera_up_angle_deg, height);
  }
  return line;
}

}  // namespace seeksim::detector::graph
