// The cells backend (CAPE-class plane extraction) on a synthetic organized frame with known planes:
// a floor seen obliquely and a wall standing on it, with depth noise that grows as z^2. Both planes
// are found, the border between them follows the true edge within the noise (not the cells' 10-pixel
// grid), a cell-sized bump on the floor is no plane; coplanar regions join across what stands in front
// of their plane, not across a gap behind it; and bad settings are refused.

#include "detector/graph/cell_planes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/check.h"

namespace seeksim::detector::graph {
namespace {

sim::CameraIntrinsics Camera() { return sim::CameraIntrinsics::FromFovy(45 * M_PI / 180, 320, 240); }

// Depth of the ray through (u, v) to the plane n . p = c (camera frame), or NaN.
float RayToPlane(const sim::CameraIntrinsics& k, int u, int v, const Eigen::Vector3d& n, double c) {
  const Eigen::Vector3d ray((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
  const double t = c / n.dot(ray);
  return t > 0 ? static_cast<float>(t) : std::numeric_limits<float>::quiet_NaN();
}

struct Scene {
  sim::SensorFrame frame;
  cv::Mat truth;  // 0 floor, 1 wall, -1 the bump
};

// The floor 1 m below a camera pitched 40 degrees down; a wall 2.2 m ahead; a bump of 4 cm on
// the floor (a box 12 x 12 px) that is no plane of either.
Scene MakeScene(std::uint64_t seed) {
  Scene s;
  const sim::CameraIntrinsics k = Camera();
  s.frame.intrinsics = k;
  s.frame.depth = cv::Mat(k.height, k.width, CV_32FC1);
  s.truth = cv::Mat(k.height, k.width, CV_32SC1);
  const double tilt = 40 * M_PI / 180;
  // Camera y down, z ahead, pitched down by `tilt`: the world's up is (0, -cos, -sin) in it.
  const Eigen::Vector3d floor_n(0, std::cos(tilt), std::sin(tilt)), wall_n(0, -std::sin(tilt), std::cos(tilt));
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0, 1);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const float floor = RayToPlane(k, u, v, floor_n, 1.0), wall = RayToPlane(k, u, v, wall_n, 2.2);
      const bool on_floor = std::isfinite(floor) && floor < wall;
      double z = on_floor ? floor : wall;
      int label = on_floor ? 0 : 1;
      if (u >= 150 && u < 162 && v >= 200 && v < 212) z -= 0.04, label = -1;
      z += (0.0005 + 0.0012 * z * z) * unit(rng);
      s.frame.depth.at<float>(v, u) = static_cast<float>(z);
      s.truth.at<int>(v, u) = label;
    }
  }
  return s;
}

TEST(CellPlanesTest, FindsBothPlanesAndTheirBorderWithinTheNoise) {
  const Scene s = MakeScene(3);
  SegmentationOptions o;
  o.method = SegmentationMethod::kCells;
  o.min_inliers = 200;
  const PlaneSegments planes = SegmentWithCells(s.frame, o);
  ASSERT_EQ(planes.count, 2);
  // Each true plane is one label over at least 97% of its pixels, the two labels differ.
  int agree = 0, total = 0, bump_planar = 0;
  std::array<std::array<int, 2>, 2> votes{};
  for (int v = 0; v < s.truth.rows; ++v) {
    for (int u = 0; u < s.truth.cols; ++u) {
      const int t = s.truth.at<int>(v, u), l = planes.labels.at<int>(v, u);
      if (t < 0) {
        bump_planar += l >= 0;
        continue;
      }
      ++total;
      if (l >= 0) ++votes[t][l];
    }
  }
  const int floor_label = votes[0][0] >= votes[0][1] ? 0 : 1, wall_label = 1 - floor_label;
  for (int v = 0; v < s.truth.rows; ++v) {
    for (int u = 0; u < s.truth.cols; ++u) {
      const int t = s.truth.at<int>(v, u), l = planes.labels.at<int>(v, u);
      if (t >= 0) agree += l == (t == 0 ? floor_label : wall_label);
    }
  }
  EXPECT_GT(static_cast<double>(agree) / total, 0.97);
  // The border row between floor and wall, per column, within 2 pixels of the truth's (at the crease the
  // planes part by about 5 mm a pixel, the noise there is 6 mm), and within one on average; the cells
  // alone would put it up to 10 pixels off.
  int off = 0, columns = 0;
  double sum = 0;
  for (int u = 0; u < s.truth.cols; u += 7) {
    int truth_row = -1, label_row = -1;
    for (int v = 0; v + 1 < s.truth.rows; ++v) {
      if (s.truth.at<int>(v, u) == 1 && s.truth.at<int>(v + 1, u) == 0) truth_row = v;
      if (planes.labels.at<int>(v, u) == wall_label && planes.labels.at<int>(v + 1, u) == floor_label) label_row = v;
    }
    if (truth_row < 0) continue;
    off = std::max(off, std::abs(label_row - truth_row));
    sum += std::abs(label_row - truth_row);
    ++columns;
  }
  ASSERT_GT(columns, 30);
  EXPECT_LE(off, 2);
  EXPECT_LE(sum / columns, 1.0);
  // The bump lies 4 cm off the floor: its pixels are no plane's.
  EXPECT_LT(bump_planar, 12 * 12 / 4);
}

// A wall 2 m ahead with a vertical strip across the whole image: a pillar in front of the wall (1.5 m)
// splits it into two regions that touch nowhere, and the wall is still one plane; a recess behind it
// (2.3 m: the gap between two drawer fronts) keeps the two halves apart.
TEST(CellPlanesTest, CoplanarRegionsJoinAcrossWhatStandsInFrontNotAcrossAGap) {
  const sim::CameraIntrinsics k = Camera();
  auto wall_with_strip = [&](double strip_z) {
    sim::SensorFrame frame;
    frame.intrinsics = k;
    frame.depth = cv::Mat(k.height, k.width, CV_32FC1);
    std::mt19937_64 rng(5);
    std::normal_distribution<double> unit(0, 1);
    for (int v = 0; v < k.height; ++v) {
      for (int u = 0; u < k.width; ++u) {
        const double z = u >= 140 && u < 180 ? strip_z : 2.0;
        frame.depth.at<float>(v, u) = static_cast<float>(z + (0.0005 + 0.0012 * z * z) * unit(rng));
      }
    }
    SegmentationOptions o;
    o.min_inliers = 200;
    return SegmentWithCells(frame, o);
  };
  const PlaneSegments pillar = wall_with_strip(1.5), recess = wall_with_strip(2.3);
  const int left = pillar.labels.at<int>(120, 60), right = pillar.labels.at<int>(120, 260);
  ASSERT_GE(left, 0);
  EXPECT_EQ(left, right);
  EXPECT_NE(pillar.labels.at<int>(120, 160), left);  // the pillar is its own plane
  const int left_r = recess.labels.at<int>(120, 60), right_r = recess.labels.at<int>(120, 260);
  ASSERT_GE(left_r, 0);
  ASSERT_GE(right_r, 0);
  EXPECT_NE(left_r, right_r);
}

// A plate facing the camera 1 m away, 60 x 60 px (six cells a side), with a finger 4 px wide along its
// plane for 36 px beyond its edge, before a wall 2 m away: no cell of the finger is planar (each is
// mostly wall), so only the refinement's passes carry the plate's plane along it.
TEST(CellPlanesTest, ASurfaceThinnerThanACellFollowsItsPlanePastTheCellsThatFitIt) {
  const sim::CameraIntrinsics k = Camera();
  sim::SensorFrame frame;
  frame.intrinsics = k;
  frame.depth = cv::Mat(k.height, k.width, CV_32FC1);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> unit(0, 1);
  auto plate = [](int u, int v) { return (u >= 100 && u < 160 && v >= 90 && v < 150) || (u >= 160 && u < 196 && v >= 118 && v < 122); };
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const double z = plate(u, v) ? 1.0 : 2.0;
      frame.depth.at<float>(v, u) = static_cast<float>(z + (0.0005 + 0.0012 * z * z) * unit(rng));
    }
  }
  SegmentationOptions o;
  o.method = SegmentationMethod::kCells;
  o.min_inliers = 200;
  auto finger_share = [&](int passes) {
    o.cells.refine_passes = passes;
    const PlaneSegments planes = SegmentWithCells(frame, o);
    const int label = planes.labels.at<int>(120, 130);
    EXPECT_GE(label, 0);
    EXPECT_NE(label, planes.labels.at<int>(40, 40));  // the plate is not the wall
    int on = 0, all = 0;
    for (int v = 118; v < 122; ++v) {
      for (int u = 160; u < 196; ++u) on += planes.labels.at<int>(v, u) == label, ++all;
    }
    return static_cast<double>(on) / all;
  };
  EXPECT_LT(finger_share(0), 0.5);  // the 3 x 3 block reaches one cell past the plate's
  EXPECT_GT(finger_share(3), 0.95);
}

TEST(CellPlanesTest, BadSettingsAreRefusedNamingTheField) {
  SegmentationOptions o;
  o.cells.cell_px = 1;
  EXPECT_THROW(o.Validate(), Error);
  o = {};
  o.cells.min_valid_fraction = 0;
  EXPECT_THROW(o.Validate(), Error);
  o = {};
  o.cells.sigma_c = -1;
  EXPECT_THROW(o.Validate(), Error);
  o = {};
  o.cells.refine_passes = -1;
  EXPECT_THROW(o.Validate(), Error);
  o = {};
  o.cells.bilateral_diameter = 16;
  EXPECT_THROW(o.Validate(), Error);
  o = {};
  o.cells.planar_sigmas = NAN;
  try {
    o.Validate();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("segmentation.cells.planar_sigmas"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace seeksim::detector::graph
