#include "detector/graph/plane_segmentation.h"

#include <pcl/features/integral_image_normal.h>
#include <pcl/segmentation/organized_multi_plane_segmentation.h>

#include <cmath>

#include "sim/check.h"
#include "sim/point_cloud.h"

namespace seeksim::detector::graph {

void SegmentationOptions::Validate() const {
  SEEKSIM_THROW_UNLESS(min_inliers >= 3, "segmentation.min_inliers = " << min_inliers << " must be >= 3");
  SEEKSIM_THROW_UNLESS(angular_threshold_deg > 0 && angular_threshold_deg < 90,
                       "segmentation.angular_threshold_deg = " << angular_threshold_deg << " must be in (0, 90)");
  SEEKSIM_THROW_UNLESS(distance_threshold > 0, "segmentation.distance_threshold = " << distance_threshold << " must be > 0");
  SEEKSIM_THROW_UNLESS(max_depth_change > 0 && normal_smoothing > 0, "segmentation normal options must be > 0");
  SEEKSIM_THROW_UNLESS(downsample >= 1 && downsample <= 8, "segmentation.downsample = " << downsample << " must be in [1, 8]");
}

PlaneSegments SegmentPlanes(const sim::RgbdFrame& frame, const SegmentationOptions& o) {
  o.Validate();
  SEEKSIM_THROW_UNLESS(!frame.depth.empty(), "SegmentPlanes: frame of camera '" << frame.camera << "' has no depth");
  const sim::PointCloud::Ptr cloud = sim::CloudInCamera(frame);
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  pcl::IntegralImageNormalEstimation<pcl::PointXYZRGB, pcl::Normal> ne;
  ne.setNormalEstimationMethod(ne.COVARIANCE_MATRIX);
  ne.setMaxDepthChangeFactor(static_cast<float>(o.max_depth_change));
  ne.setNormalSmoothingSize(static_cast<float>(o.normal_smoothing));
  ne.setDepthDependentSmoothing(true);
  ne.setInputCloud(cloud);
  ne.compute(*normals);

  pcl::OrganizedMultiPlaneSegmentation<pcl::PointXYZRGB, pcl::Normal, pcl::Label> mps;
  mps.setMinInliers(static_cast<unsigned>(o.min_inliers));
  mps.setAngularThreshold(o.angular_threshold_deg * M_PI / 180);
  mps.setDistanceThreshold(o.distance_threshold);
  mps.setInputNormals(normals);
  mps.setInputCloud(cloud);
  std::vector<pcl::PlanarRegion<pcl::PointXYZRGB>, Eigen::aligned_allocator<pcl::PlanarRegion<pcl::PointXYZRGB>>> regions;
  std::vector<pcl::ModelCoefficients> coefficients;
  std::vector<pcl::PointIndices> inliers, boundary_indices;
  pcl::PointCloud<pcl::Label>::Ptr labels(new pcl::PointCloud<pcl::Label>);
  std::vector<pcl::PointIndices> label_indices;
  mps.segmentAndRefine(regions, coefficients, inliers, labels, label_indices, boundary_indices);

  PlaneSegments out;
  out.labels = cv::Mat(frame.depth.size(), CV_32SC1, cv::Scalar(-1));
  const int w = frame.depth.cols;
  for (size_t i = 0; i < inliers.size(); ++i) {
    for (int index : inliers[i].indices) out.labels.at<int>(index / w, index % w) = static_cast<int>(i);
  }
  out.count = static_cast<int>(inliers.size());
  return out;
}

}  // namespace seeksim::detector::graph
