#include "detector/graph/plane_segmentation.h"

#include "detector/graph/cell_planes.h"

#include <pcl/console/print.h>
#include <pcl/features/integral_image_normal.h>
#include <pcl/segmentation/euclidean_cluster_comparator.h>
#include <pcl/segmentation/organized_connected_component_segmentation.h>
#include <pcl/segmentation/organized_multi_plane_segmentation.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/rgbd.hpp>

#include "detector/graph/union_find.h"
#include "sim/check.h"
#include "sim/lens_distortion.h"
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
  SEEKSIM_THROW_UNLESS(reference_width >= 0 && reference_width <= 100000,
                       "segmentation.reference_width = " << reference_width << " must be in [0, 100000]");
  SEEKSIM_THROW_UNLESS(normal_bands >= 0, "segmentation.normal_bands = " << normal_bands << " must be >= 0");
  SEEKSIM_THROW_UNLESS(merge_angle_deg >= 0 && merge_angle_deg < 45,
                       "segmentation.merge_angle_deg = " << merge_angle_deg << " must be in [0, 45)");
  SEEKSIM_THROW_UNLESS(merge_min_contact >= 1, "segmentation.merge_min_contact = " << merge_min_contact << " must be >= 1");
  cells.Validate();
}

void CellPlaneOptions::Validate() const {
  SEEKSIM_THROW_UNLESS(cell_px >= 2 && cell_px <= 64, "segmentation.cells.cell_px = " << cell_px << " must be in [2, 64]");
  SEEKSIM_THROW_UNLESS(min_valid_fraction > 0 && min_valid_fraction <= 1,
                       "segmentation.cells.min_valid_fraction = " << min_valid_fraction << " must be in (0, 1]");
  SEEKSIM_THROW_UNLESS(std::isfinite(sigma_c) && std::isfinite(sigma_q) && sigma_c > 0 && sigma_q >= 0,
                       "segmentation.cells: sigma_c = " << sigma_c << " and sigma_q = " << sigma_q << " must be > 0 and >= 0");
  SEEKSIM_THROW_UNLESS(planar_sigmas > 0 && std::isfinite(planar_sigmas),
                       "segmentation.cells.planar_sigmas = " << planar_sigmas << " must be > 0");
  SEEKSIM_THROW_UNLESS(bilateral_diameter >= 0 && bilateral_diameter <= 15,
                       "segmentation.cells.bilateral_diameter = " << bilateral_diameter << " must be in [0, 15]");
  SEEKSIM_THROW_UNLESS(max_incidence_deg > 0 && max_incidence_deg <= 90,
                       "segmentation.cells.max_incidence_deg = " << max_incidence_deg << " must be in (0, 90]");
  SEEKSIM_THROW_UNLESS(refine_passes >= 0 && refine_passes <= 16,
                       "segmentation.cells.refine_passes = " << refine_passes << " must be in [0, 16]");
}

void ClusterOptions::Validate() const {
  SEEKSIM_THROW_UNLESS(distance > 0 && std::isfinite(distance), "clusters.distance = " << distance << " must be > 0");
  SEEKSIM_THROW_UNLESS(min_points >= 1, "clusters.min_points = " << min_points << " must be >= 1");
}

SegmentationOptions SegmentationOptions::ForWidth(int width) const {
  SEEKSIM_THROW_UNLESS(width >= 1, "segmentation: a frame " << width << " pixels wide");
  if (reference_width == 0) return *this;
  const double ratio = static_cast<double>(width) / reference_width;
  SegmentationOptions scaled = *this;
  scaled.downsample = std::clamp(static_cast<int>(std::lround(downsample * ratio)), 1, 8);
  scaled.min_inliers = std::max(3, static_cast<int>(std::lround(min_inliers * ratio * ratio)));
  scaled.normal_smoothing = normal_smoothing * ratio;
  scaled.reference_width = 0;
  return scaled;
}

SegmentationOptions SegmentationOptions::OnDownsampledGrid() const {
  SegmentationOptions scaled = *this;
  scaled.min_inliers = std::max(3, min_inliers / (downsample * downsample));
  scaled.normal_smoothing = std::max(2.0, normal_smoothing / downsample);
  return scaled;
}

namespace {

// The frame with its depth bilaterally filtered (holes stay holes and are not smoothed into).
sim::SensorFrame SmoothDepth(const sim::SensorFrame& frame, int diameter, double sigma_depth) {
  if (diameter < 2) return frame;
  const cv::Mat hole = frame.depth != frame.depth;  // true at NaN
  cv::Mat filled = frame.depth.clone();
  cv::patchNaNs(filled, 0);
  cv::Mat smooth;
  // Holes are 0 m: far from any surface's depth, so they get no weight.
  cv::bilateralFilter(filled, smooth, diameter, sigma_depth, diameter / 2.0);
  smooth.setTo(std::numeric_limits<float>::quiet_NaN(), hole);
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

// Merges adjacent coplanar planes (SegmentationOptions::merge_angle_deg) of `labels` in place; `planes`
// holds each label's unit normal n and offset d (n.p + d = 0) in the camera frame. Returns the new count.
int MergeCoplanar(cv::Mat& labels, const std::vector<Eigen::Vector4d>& planes, const pcl::PointCloud<pcl::PointXYZRGB>& cloud,
                  const SegmentationOptions& o) {
  const int n = static_cast<int>(planes.size());
  if (o.merge_angle_deg <= 0 || n < 2) return n;
  // Contact: 4-neighbour pixel pairs with one label each side; centroids of each plane's points.
  std::vector<int> contact(static_cast<size_t>(n) * n, 0);
  std::vector<Eigen::Vector3d> centroid(n, Eigen::Vector3d::Zero());
  std::vector<int> count(n, 0);
  for (int v = 0; v < labels.rows; ++v) {
    for (int u = 0; u < labels.cols; ++u) {
      const int a = labels.at<int>(v, u);
      if (a < 0) continue;
      const pcl::PointXYZRGB& p = cloud.at(u, v);
      centroid[a] += Eigen::Vector3d(p.x, p.y, p.z);
      ++count[a];
      for (const auto& [du, dv] : {std::pair{1, 0}, std::pair{0, 1}}) {
        if (u + du >= labels.cols || v + dv >= labels.rows) continue;
        const int b = labels.at<int>(v + dv, u + du);
        if (b >= 0 && b != a) ++contact[std::min(a, b) * n + std::max(a, b)];
      }
    }
  }
  for (int i = 0; i < n; ++i) centroid[i] /= std::max(1, count[i]);
  const double cos_limit = std::cos(o.merge_angle_deg * M_PI / 180);
  auto near_plane = [&](int of, int plane) {
    const double z = centroid[of].z();
    return std::abs(planes[plane].head<3>().dot(centroid[of]) + planes[plane][3]) <= o.distance_threshold * std::max(1.0, z * z);
  };
  std::vector<int> parent = Singletons(n);
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      if (contact[a * n + b] < o.merge_min_contact) continue;
      if (std::abs(planes[a].head<3>().dot(planes[b].head<3>())) < cos_limit) continue;
      if (near_plane(a, b) && near_plane(b, a)) parent[Root(parent, b)] = Root(parent, a);
    }
  }
  std::vector<int> relabel(n, -1);
  int next = 0;
  for (int i = 0; i < n; ++i) {
    const int root = Root(parent, i);
    if (relabel[root] < 0) relabel[root] = next++;
    relabel[i] = relabel[root];
  }
  for (int v = 0; v < labels.rows; ++v) {
    for (int u = 0; u < labels.cols; ++u) {
      int& l = labels.at<int>(v, u);
      if (l >= 0) l = relabel[l];
    }
  }
  return next;
}

// PCL's integral-image normals of an organized cloud, its rows split into one band per core. Each
// band's estimator builds the same integral images and depth-change map over the whole cloud, so a
// band's normals are those one pass over the image gives. One pass (computeFeatureFull) leaves the
// last `border` rows and columns without a normal; a band (computeFeaturePart) computes the first
// of them, so that row and that column are cleared here: the normals equal one pass's, bit for bit.
pcl::PointCloud<pcl::Normal>::Ptr EstimateNormals(const pcl::PointCloud<pcl::PointXYZRGB>::Ptr& cloud, const SegmentationOptions& o) {
  const int w = static_cast<int>(cloud->width), h = static_cast<int>(cloud->height);
  const int bands = std::clamp(o.normal_bands > 0 ? o.normal_bands : cv::getNumThreads(), 1, std::max(1, h / 16));
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>(w, h));
  const auto estimate = [&](int band) {
    pcl::IntegralImageNormalEstimation<pcl::PointXYZRGB, pcl::Normal> ne;
    ne.setNormalEstimationMethod(ne.COVARIANCE_MATRIX);
    ne.setMaxDepthChangeFactor(static_cast<float>(o.max_depth_change));
    ne.setNormalSmoothingSize(static_cast<float>(o.normal_smoothing));
    ne.setDepthDependentSmoothing(true);
    ne.setInputCloud(cloud);
    if (bands == 1) {
      ne.compute(*normals);
      return;
    }
    const int v0 = h * band / bands, v1 = h * (band + 1) / bands;
    pcl::IndicesPtr rows(new pcl::Indices(static_cast<size_t>(v1 - v0) * w));
    std::iota(rows->begin(), rows->end(), v0 * w);
    ne.setIndices(rows);
    pcl::PointCloud<pcl::Normal> part;
    ne.compute(part);
    std::copy(part.begin(), part.end(), normals->begin() + static_cast<std::ptrdiff_t>(v0) * w);
  };
  cv::parallel_for_(cv::Range(0, bands), [&](const cv::Range& r) {
    for (int band = r.start; band < r.end; ++band) estimate(band);
  });
  normals->width = w;
  normals->height = h;
  normals->is_dense = false;
  const int border = static_cast<int>(static_cast<float>(o.normal_smoothing));
  if (bands > 1 && border > 0 && border < std::min(w, h)) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const auto clear = [&](int u, int v) {
      pcl::Normal& n = normals->at(u, v);
      n.normal_x = n.normal_y = n.normal_z = n.curvature = nan;
    };
    for (int u = 0; u < w; ++u) clear(u, h - border);
    for (int v = 0; v < h; ++v) clear(w - border, v);
  }
  return normals;
}

// RANSAC planes in the pieces the planes left (SegmentationOptions::split_remainder), added to `out`.
void SplitRemainder(const sim::SensorFrame& frame, const pcl::PointCloud<pcl::PointXYZRGB>::Ptr& cloud, const SegmentationOptions& o,
                    PlaneSegments& out) {
  const int w = static_cast<int>(cloud->width), h = static_cast<int>(cloud->height);
  ClusterOptions pieces;
  pieces.min_points = 2 * o.min_inliers;
  const PlaneSegments rest = ClusterRemainder(frame, out, pieces);
  // A piece with no plane in it is an answer here, not an error for PCL to print.
  const pcl::console::VERBOSITY_LEVEL verbosity = pcl::console::getVerbosityLevel();
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  pcl::SACSegmentation<pcl::PointXYZRGB> sac;
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setMaxIterations(200);
  sac.setInputCloud(cloud);
  // Each piece's pixels and mean depth, in one pass over the image.
  const int first = out.count, pieces_found = rest.count - out.count;
  std::vector<pcl::IndicesPtr> indices(pieces_found);
  std::vector<double> z_sum(pieces_found, 0.0);
  for (pcl::IndicesPtr& piece : indices) piece.reset(new pcl::Indices);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const int piece = rest.labels.at<int>(v, u) - first;
      if (piece < 0) continue;
      indices[piece]->push_back(v * w + u);
      z_sum[piece] += cloud->at(u, v).z;
    }
  }
  for (int piece = 0; piece < pieces_found; ++piece) {
    pcl::IndicesPtr left = indices[piece];
    const double z = z_sum[piece] / std::max<size_t>(1, left->size());
    sac.setDistanceThreshold(o.distance_threshold * std::max(1.0, z * z) / 2);
    for (int round = 0; round < 6 && static_cast<int>(left->size()) >= o.min_inliers; ++round) {
      sac.setIndices(left);
      pcl::PointIndices inliers;
      pcl::ModelCoefficients model;
      sac.segment(inliers, model);
      if (static_cast<int>(inliers.indices.size()) < o.min_inliers) break;
      // The largest image-connected part of the inliers is the plane; the rest stays for later rounds.
      cv::Mat mask(h, w, CV_8UC1, cv::Scalar(0));
      for (int i : inliers.indices) mask.at<unsigned char>(i / w, i % w) = 255;
      cv::Mat parts, stats, centroids;
      const int n = cv::connectedComponentsWithStats(mask, parts, stats, centroids, 4, CV_32S);
      int best = 0;
      for (int c = 1; c < n; ++c) {
        if (best == 0 || stats.at<int>(c, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) best = c;
      }
      if (best == 0 || stats.at<int>(best, cv::CC_STAT_AREA) < o.min_inliers) break;
      pcl::IndicesPtr next(new pcl::Indices);
      for (int i : *left) {
        if (parts.at<int>(i / w, i % w) == best) {
          out.labels.at<int>(i / w, i % w) = out.count;
        } else {
          next->push_back(i);
        }
      }
      ++out.count;
      left = next;
    }
  }
  pcl::console::setVerbosityLevel(verbosity);
}

}  // namespace

PlaneSegments ClusterRemainder(const sim::SensorFrame& frame, const PlaneSegments& planes, const ClusterOptions& o) {
  o.Validate();
  SEEKSIM_THROW_UNLESS(planes.labels.size() == frame.depth.size(), "ClusterRemainder: the planes' labels and the frame differ in size");
  const sim::PointCloud::Ptr cloud = sim::CloudInCamera(frame);
  // Plane points carry label 1, every other point label 0. PCL's comparator joins only points whose
  // labels are in its "exclude" set (despite the name), so the set is {0}.
  pcl::PointCloud<pcl::Label>::Ptr labels(new pcl::PointCloud<pcl::Label>(cloud->width, cloud->height));
  const int w = frame.depth.cols;
  for (int v = 0; v < frame.depth.rows; ++v) {
    for (int u = 0; u < w; ++u) (*labels)[v * w + u].label = planes.labels.at<int>(v, u) >= 0 ? 1 : 0;
  }
  pcl::EuclideanClusterComparator<pcl::PointXYZRGB, pcl::Label>::Ptr comparator(
      new pcl::EuclideanClusterComparator<pcl::PointXYZRGB, pcl::Label>);
  comparator->setInputCloud(cloud);
  comparator->setLabels(labels);
  comparator->setExcludeLabels(std::make_shared<const std::set<std::uint32_t>>(std::set<std::uint32_t>{0}));
  comparator->setDistanceThreshold(static_cast<float>(o.distance), true);
  pcl::OrganizedConnectedComponentSegmentation<pcl::PointXYZRGB, pcl::Label> segmentation(comparator);
  segmentation.setInputCloud(cloud);
  pcl::PointCloud<pcl::Label> clusters;
  std::vector<pcl::PointIndices> indices;
  segmentation.segment(clusters, indices);
  PlaneSegments out{planes.labels.clone(), planes.count};
  for (const pcl::PointIndices& piece : indices) {
    if (static_cast<int>(piece.indices.size()) < o.min_points) continue;
    const int first = piece.indices.front();
    if (planes.labels.at<int>(first / w, first % w) >= 0 || !std::isfinite((*cloud)[first].z)) continue;
    for (int index : piece.indices) out.labels.at<int>(index / w, index % w) = out.count;
    ++out.count;
  }
  return out;
}

PlaneSegments SegmentPlanes(const sim::SensorFrame& raw, const SegmentationOptions& o) {
  // A calibrated lens's frame is seen as the pinhole image of its K.
  if (raw.intrinsics.distortion.any()) return SegmentPlanes(sim::Undistorted(raw), o);
  o.Validate();
  SEEKSIM_THROW_UNLESS(!raw.depth.empty(), "SegmentPlanes: frame of camera '" << raw.camera << "' has no depth");
  const bool cells = o.method == SegmentationMethod::kCells;
  const sim::SensorFrame frame = SmoothDepth(raw, cells ? o.cells.bilateral_diameter : o.bilateral_diameter, o.bilateral_sigma_depth);
  if (o.method == SegmentationMethod::kOpenCv) return SegmentWithOpenCv(frame, o);
  if (o.method == SegmentationMethod::kCells) return SegmentWithCells(frame, o);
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
  const pcl::PointCloud<pcl::Normal>::Ptr normals = EstimateNormals(cloud, o);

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
  if (o.merge_angle_deg > 0) {
    std::vector<Eigen::Vector4d> planes;
    for (const pcl::ModelCoefficients& m : coefficients) {
      Eigen::Vector4d c(m.values[0], m.values[1], m.values[2], m.values[3]);
      planes.push_back(c / c.head<3>().norm());
    }
    out.count = MergeCoplanar(out.labels, planes, *cloud, o);
  }
  if (o.split_remainder) SplitRemainder(frame, cloud, o, out);
  return out;
}

}  // namespace seeksim::detector::graph
