#include "detector/graph/plane_segmentation.h"

#include <pcl/features/integral_image_normal.h>
#include <pcl/segmentation/organized_multi_plane_segmentation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <opencv2/rgbd.hpp>

#include "sim/check.h"
#include "sim/point_cloud.h"

namespace seeksim::detector::graph {

void SegmentationOptions::Validate() const {
  SEEKSIM_THROW_UNLESS(min_inliers >= 3, "segmentation.min_inliers = " << min_inliers << " must be >= 3");
  SEEKSIM_THROW_UNLESS(angular_threshold_deg > 0 && angular_threshold_deg < 90,
                       "segmentation.angular_threshold_deg = " << angular_threshold_deg << " must be in (0, 90)");
  SEEKSIM_THROW_UNLESS(distance_threshold > 0, "segmentation.distance_threshold = " << distance_threshold << " must be > 0");
  SEEKSIM_THROW_UNLESS(max_curvature > 0, "segmentation.max_curvature = " << max_curvature << " must be > 0");
  SEEKSIM_THROW_UNLESS(max_depth_change > 0 && normal_smoothing > 0, "segmentation normal options must be > 0");
  SEEKSIM_THROW_UNLESS(bilateral_diameter >= 0 && bilateral_diameter <= 15,
                       "segmentation.bilateral_diameter = " << bilateral_diameter << " must be in [0, 15]");
  SEEKSIM_THROW_UNLESS(bilateral_sigma_depth > 0,
                       "segmentation.bilateral_sigma_depth = " << bilateral_sigma_depth << " must be > 0");
  SEEKSIM_THROW_UNLESS(downsample >= 1 && downsample <= 8, "segmentation.downsample = " << downsample << " must be in [1, 8]");
}

SegmentationOptions SegmentationOptions::OnDownsampledGrid() const {
  SegmentationOptions scaled = *this;
  scaled.min_inliers = std::max(3, min_inliers / (downsample * downsample));
  scaled.normal_smoothing = std::max(2.0, normal_smoothing / downsample);
  return scaled;
}

namespace {

// The frame with its depth bilaterally filtered (holes stay holes and are not smoothed into).
sim::SensorFrame SmoothDepth(const sim::SensorFrame& frame, const SegmentationOptions& o) {
  if (o.bilateral_diameter < 2) return frame;
  cv::Mat valid = frame.depth == frame.depth;  // false at NaN
  cv::Mat filled = frame.depth.clone();
  filled.setTo(0, ~valid);
  cv::Mat smooth;
  // Holes are 0 m: far from any surface's depth, so they get no weight.
  cv::bilateralFilter(filled, smooth, o.bilateral_diameter, o.bilateral_sigma_depth, o.bilateral_diameter / 2.0);
  smooth.setTo(std::numeric_limits<float>::quiet_NaN(), ~valid);
  sim::SensorFrame out = frame;
  out.depth = smooth;
  return out;
}

PlaneSegments SegmentWithOpenCv(const sim::SensorFrame& frame, const SegmentationOptions& o) {
  const sim::CameraIntrinsics& k = frame.intrinsics;
  const cv::Mat K = (cv::Mat_<float>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  cv::Mat points;
  cv::rgbd::depthTo3d(frame.depth, K, points);
  cv::rgbd::RgbdNormals normals_of(frame.depth.rows, frame.depth.cols, CV_32F, K, 5,
                                   cv::rgbd::RgbdNormals::RGBD_NORMALS_METHOD_FALS);
  cv::Mat normals;
  normals_of(points, normals);
  const int block = std::max(4, static_cast<int>(std::sqrt(static_cast<double>(o.min_inliers)) / 2));
  cv::rgbd::RgbdPlane planes(cv::rgbd::RgbdPlane::RGBD_PLANE_METHOD_DEFAULT, block, o.min_inliers, o.distance_threshold,
                             0.0015, 0, 0);
  cv::Mat mask;
  std::vector<cv::Vec4f> coefficients;
  planes(points, normals, mask, coefficients);
  PlaneSegments out;
  out.labels = cv::Mat(frame.depth.size(), CV_32SC1, cv::Scalar(-1));
  for (int v = 0; v < mask.rows; ++v) {
    for (int u = 0; u < mask.cols; ++u) {
      const unsigned char l = mask.at<unsigned char>(v, u);
      if (l != 255) out.labels.at<int>(v, u) = l;  // 255 = no plane
    }
  }
  out.count = static_cast<int>(coefficients.size());
  return out;
}

}  // namespace

PlaneSegments SegmentPlanes(const sim::SensorFrame& raw, const SegmentationOptions& o) {
  o.Validate();
  SEEKSIM_THROW_UNLESS(!raw.depth.empty(), "SegmentPlanes: frame of camera '" << raw.camera << "' has no depth");
  const sim::SensorFrame frame = SmoothDepth(raw, o);
  if (o.method == SegmentationMethod::kOpenCv) return SegmentWithOpenCv(frame, o);
  const sim::PointCloud::Ptr cloud = sim::CloudInCamera(frame);
  // PCL's region-boundary tracer (OrganizedConnectedComponentSegmentation::findLabeledRegionBoundary,
  // PCL 1.13) can walk forever around a region that touches the image border: a one-pixel frame of
  // no returns keeps every region off the border. Found on a drawer view of `seeksim generate`.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const int cw = static_cast<int>(cloud->width), ch = static_cast<int>(cloud->height);
  for (int v = 0; v < ch; ++v) {
    for (int u = 0; u < cw; ++u) {
      if (v == 0 || u == 0 || v == ch - 1 || u == cw - 1) cloud->at(u, v).x = cloud->at(u, v).y = cloud->at(u, v).z = nan;
    }
  }
  cloud->is_dense = false;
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
  mps.setMaximumCurvature(o.max_curvature);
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
