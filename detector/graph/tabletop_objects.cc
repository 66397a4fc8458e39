#include "detector/graph/tabletop_objects.h"

#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <cmath>

#include "sim/check.h"

namespace seeksim::detector::graph {

void TabletopOptions::Validate() const {
  SEEKSIM_THROW_UNLESS(max_tilt_deg > 0 && max_tilt_deg < 90, "tabletop: max_tilt_deg = " << max_tilt_deg << " must be in (0, 90)");
  SEEKSIM_THROW_UNLESS(min_height >= 0 && max_height > min_height,
                       "tabletop: heights [" << min_height << ", " << max_height << "] must have 0 <= min < max");
  SEEKSIM_THROW_UNLESS(margin >= 0, "tabletop: margin = " << margin << " must be >= 0");
  SEEKSIM_THROW_UNLESS(cluster_tolerance > 0, "tabletop: cluster_tolerance = " << cluster_tolerance << " must be > 0");
  SEEKSIM_THROW_UNLESS(min_points >= 1, "tabletop: min_points = " << min_points << " must be >= 1");
}

std::optional<int> FindTable(const SceneGraph& g, const TabletopOptions& o) {
  o.Validate();
  std::optional<int> best;
  for (int s = 0; s < g.size(); ++s) {
    const SurfaceNode& n = g.node(s, feature::kPlane);
    if (n.normal_B.z() < std::cos(o.max_tilt_deg * M_PI / 180)) continue;
    if (!best || n.pixels.size() > g.node(*best, 0).pixels.size()) best = n.id;
  }
  return best;
}

std::vector<TabletopObject> FindTabletopObjects(const SceneGraph& g, int table, const TabletopOptions& o) {
  o.Validate();
  SEEKSIM_THROW_UNLESS(table >= 0 && table < g.size(), "tabletop: table node " << table << " is not in the graph of " << g.size());
  const SurfaceNode& t = g.node(table);
  const Eigen::Vector3d up = t.normal_B.z() >= 0 ? t.normal_B : Eigen::Vector3d(-t.normal_B);
  // Points above the plane, inside the table's extents (in its principal axes).
  pcl::PointCloud<pcl::PointXYZ>::Ptr above(new pcl::PointCloud<pcl::PointXYZ>);
  const cv::Mat& points = g.points_B();
  for (int v = 0; v < points.rows; ++v) {
    for (int u = 0; u < points.cols; ++u) {
      const cv::Vec3f& q = points.at<cv::Vec3f>(v, u);
      if (!std::isfinite(q[0])) continue;
      const Eigen::Vector3d p(q[0], q[1], q[2]);
      const Eigen::Vector3d d = p - t.centre_B;
      const double h = d.dot(up);
      if (h < o.min_height || h > o.max_height) continue;
      if (std::abs(d.dot(t.axis1_B)) > 0.5 * t.extent1 + o.margin || std::abs(d.dot(t.axis2_B)) > 0.5 * t.extent2 + o.margin) continue;
      above->push_back(pcl::PointXYZ(q[0], q[1], q[2]));
    }
  }
  std::vector<TabletopObject> out;
  if (above->empty()) return out;
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(above);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(o.cluster_tolerance);
  ec.setMinClusterSize(o.min_points);
  ec.setMaxClusterSize(static_cast<int>(above->size()));
  ec.setSearchMethod(tree);
  ec.setInputCloud(above);
  std::vector<pcl::PointIndices> clusters;
  ec.extract(clusters);
  for (const pcl::PointIndices& c : clusters) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    for (int i : c.indices) {
      const Eigen::Vector3d p = (*above)[i].getVector3fMap().cast<double>();
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    // The object stands on the table: its box reaches down to the plane (the camera sees its top and sides).
    const Eigen::Vector2d dxy = 0.5 * (lo + hi).head<2>() - t.centre_B.head<2>();
    const double table_z = t.centre_B.z() - up.head<2>().dot(dxy) / up.z();  // the plane under the object
    lo.z() = std::min(lo.z(), table_z);
    out.push_back({0.5 * (lo + hi), hi - lo, static_cast<int>(c.indices.size())});
  }
  std::sort(out.begin(), out.end(), [](const TabletopObject& a, const TabletopObject& b) { return a.points > b.points; });
  return out;
}

}  // namespace seeksim::detector::graph
