#include "sim/ground_truth.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "sim/check.h"

namespace seeksim::sim {
namespace {

// Half extents of a geom's axis-aligned box in its own frame; false for planes.
bool GeomHalfExtents(const mjModel& m, int g, Eigen::Vector3d& half) {
  const mjtNum* s = m.geom_size + 3 * g;
  switch (m.geom_type[g]) {
    case mjGEOM_PLANE: return false;
    case mjGEOM_SPHERE: half.setConstant(s[0]); return true;
    case mjGEOM_CAPSULE: half = Eigen::Vector3d(s[0], s[0], s[1] + s[0]); return true;
    case mjGEOM_CYLINDER: half = Eigen::Vector3d(s[0], s[0], s[1]); return true;
    case mjGEOM_BOX:
    case mjGEOM_ELLIPSOID: half = Eigen::Vector3d(s[0], s[1], s[2]); return true;
    default: half.setConstant(m.geom_rbound[g]); return true;
  }
}

}  // namespace

std::array<Eigen::Vector3d, 8> BoxCorners(const Eigen::Isometry3d& X, const Eigen::Vector3d& centre,
                                          const Eigen::Vector3d& half) {
  std::array<Eigen::Vector3d, 8> corners;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d sign(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
    corners[i] = X * (centre + sign.cwiseProduct(half));
  }
  return corners;
}

std::array<Eigen::Vector3d, 8> ObjectTruth::BoxCornersInBase() const {
  return BoxCorners(X_BO, box_center_O, box_half_extents);
}

std::vector<ObjectTruth> ObjectsInWorld(const World& world) {
  const mjModel& m = world.model();
  std::vector<ObjectTruth> objects;
  for (int b = 1; b < m.nbody; ++b) {
    if (m.body_parentid[b] != 0) continue;
    ObjectTruth o;
    o.name = world.name_of(mjOBJ_BODY, b);
    o.body = b;
    o.X_BO = world.body_pose(b);
    const Eigen::Isometry3d X_OB = o.X_BO.inverse();
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    for (int g = 0; g < m.ngeom; ++g) {
      if (m.body_rootid[m.geom_bodyid[g]] != b) continue;
      Eigen::Vector3d half;
      if (!GeomHalfExtents(m, g, half)) continue;
      const Eigen::Isometry3d X_OG =
          X_OB * PoseFromMujoco(world.data().geom_xpos + 3 * g, world.data().geom_xmat + 9 * g);
      // Extent of a rotated box along each axis of O: |R| * half.
      const Eigen::Vector3d reach = X_OG.linear().cwiseAbs() * half;
      lo = lo.cwiseMin(X_OG.translation() - reach);
      hi = hi.cwiseMax(X_OG.translation() + reach);
    }
    if (!lo.allFinite()) continue;
    o.box_center_O = 0.5 * (lo + hi);
    o.box_half_extents = 0.5 * (hi - lo);
    objects.push_back(o);
  }
  return objects;
}

std::vector<VisibleTruth> VisibleObjects(const World& world, const RgbdFrame& frame) {
  SEEKSIM_THROW_UNLESS(!frame.body_labels.empty(),
                       "frame of camera '" << frame.camera << "' was rendered without labels");
  const mjModel& m = world.model();
  std::vector<VisibleTruth> result;
  for (const ObjectTruth& o : ObjectsInWorld(world)) {
    VisibleTruth v;
    v.object = o;
    v.mask = cv::Mat::zeros(frame.body_labels.size(), CV_8UC1);
    for (int r = 0; r < frame.body_labels.rows; ++r) {
      const int* body = frame.body_labels.ptr<int>(r);
      unsigned char* mask = v.mask.ptr<unsigned char>(r);
      for (int c = 0; c < frame.body_labels.cols; ++c) {
        if (body[c] >= 0 && m.body_rootid[body[c]] == o.body) mask[c] = 255;
      }
    }
    v.visible_pixels = cv::countNonZero(v.mask);
    if (v.visible_pixels > 0) v.bbox = cv::boundingRect(v.mask);
    result.push_back(std::move(v));
  }
  return result;
}

}  // namespace seeksim::sim
