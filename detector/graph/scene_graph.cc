#include "detector/graph/scene_graph.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"

namespace seeksim::detector::graph {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Robust extent along a direction: the 1st to 99th percentile of projections;
// `middle` gets the midpoint of that range (relative to c).
double Extent(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& c, const Eigen::Vector3d& axis,
              double* middle) {
  std::vector<double> t;
  t.reserve(points.size());
  for (const auto& p : points) t.push_back((p - c).dot(axis));
  const size_t lo = t.size() / 100, hi = t.size() - 1 - t.size() / 100;
  std::nth_element(t.begin(), t.begin() + lo, t.end());
  const double a = t[lo];
  std::nth_element(t.begin(), t.begin() + hi, t.end());
  *middle = 0.5 * (t[hi] + a);
  return t[hi] - a;
}

}  // namespace

void PrincipalExtents(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d& centroid, Eigen::Vector3d& axis1,
                      Eigen::Vector3d& axis2, Eigen::Vector3d& normal, double& extent1, double& extent2,
                      Eigen::Vector3d* centre) {
  SEEKSIM_THROW_UNLESS(points.size() >= 3, "PrincipalExtents: " << points.size() << " points");
  centroid.setZero();
  for (const auto& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) cov += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);  // ascending eigenvalues
  normal = eig.eigenvectors().col(0);
  axis2 = eig.eigenvectors().col(1);
  axis1 = eig.eigenvectors().col(2);
  double m1 = 0, m2 = 0;
  extent1 = Extent(points, centroid, axis1, &m1);
  extent2 = Extent(points, centroid, axis2, &m2);
  if (centre) *centre = centroid + m1 * axis1 + m2 * axis2;
}

sim::SensorFrame Subsample(const sim::SensorFrame& frame, int step) {
  SEEKSIM_THROW_UNLESS(step >= 1, "Subsample: step " << step << " must be >= 1");
  if (step == 1) return frame;
  sim::SensorFrame small = frame;
  const int w = (frame.depth.cols + step - 1) / step, h = (frame.depth.rows + step - 1) / step;
  small.depth.create(h, w, CV_32FC1);
  small.rgb.create(h, w, CV_8UC3);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      small.depth.at<float>(v, u) = frame.depth.at<float>(v * step, u * step);
      small.rgb.at<cv::Vec3b>(v, u) = frame.rgb.at<cv::Vec3b>(v * step, u * step);
    }
  }
  // Pixel (u', v') is pixel (step u', step v'): x = (step u' - cx) / fx = (u' - cx/step) / (fx/step).
  small.intrinsics.width = w;
  small.intrinsics.height = h;
  small.intrinsics.fx /= step;
  small.intrinsics.fy /= step;
  small.intrinsics.cx /= step;
  small.intrinsics.cy /= step;
  return small;
}

SceneGraph SceneGraph::Build(const sim::SensorFrame& full, const SegmentationOptions& options) {
  options.Validate();
  const auto t0 = std::chrono::steady_clock::now();
  const sim::SensorFrame frame = Subsample(full, options.downsample);
  const PlaneSegments segments = SegmentPlanes(frame, options.OnDownsampledGrid());
  const double seg_ms = MsSince(t0);
  const auto t1 = std::chrono::steady_clock::now();
  SceneGraph g = FromLabels(frame, segments.labels, segments.count);
  g.segmentation_ms = seg_ms;
  g.build_ms = MsSince(t1);
  return g;
}

SceneGraph SceneGraph::FromLabels(const sim::SensorFrame& frame, const cv::Mat& labels, int count) {
  SEEKSIM_THROW_UNLESS(labels.type() == CV_32SC1 && labels.size() == frame.depth.size(),
                       "SceneGraph: labels must be int32 of the frame's size");
  SceneGraph g;
  g.labels_ = labels.clone();
  const int w = frame.depth.cols, h = frame.depth.rows;
  g.points_B_.create(h, w, CV_32FC3);
  const Eigen::Isometry3d& X = frame.X_BC;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const float z = frame.depth.at<float>(v, u);
      cv::Vec3f& out = g.points_B_.at<cv::Vec3f>(v, u);
      if (!std::isfinite(z)) {
        out = cv::Vec3f(NAN, NAN, NAN);
        continue;
      }
      const Eigen::Vector3d p = X * frame.intrinsics.Backproject(u, v, z);
      out = cv::Vec3f(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
    }
  }
  g.nodes_.resize(count);
  for (int i = 0; i < count; ++i) g.nodes_[i].id = i;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const int l = labels.at<int>(v, u);
      if (l < 0 || l >= count) continue;
      const cv::Vec3f& p = g.points_B_.at<cv::Vec3f>(v, u);
      if (!std::isfinite(p[0])) continue;
      g.nodes_[l].pixels.emplace_back(u, v);
      g.nodes_[l].points_B.emplace_back(p[0], p[1], p[2]);
    }
  }
  const Eigen::Vector3d camera = X.translation();
  for (SurfaceNode& n : g.nodes_) {
    if (n.points_B.size() < 3) continue;
    PrincipalExtents(n.points_B, n.centroid_B, n.axis1_B, n.axis2_B, n.normal_B, n.extent1, n.extent2, &n.centre_B);
    if (n.normal_B.dot(camera - n.centroid_B) < 0) n.normal_B = -n.normal_B;
    // Contour on the surface's own box (offset back to image coordinates), every boundary pixel: lifting
    // a dense outline onto the plane stays faithful where some boundary pixels have no depth.
    n.bbox = cv::boundingRect(n.pixels);
    cv::Mat mask = cv::Mat::zeros(n.bbox.size(), CV_8UC1);
    for (const cv::Point& p : n.pixels) mask.at<unsigned char>(p.y - n.bbox.y, p.x - n.bbox.x) = 255;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, n.bbox.tl());
    size_t best = 0;
    for (size_t c = 0; c < contours.size(); ++c) {
      if (cv::contourArea(contours[c]) > cv::contourArea(contours[best])) best = c;
    }
    if (!contours.empty()) n.contour = contours[best];
  }
  // Edges: every pair. Two surfaces are adjacent when each comes within
  // `reach` (about 6 cm at the surface's depth, so a dropout band or a lip
  // between them does not separate them) of the other in the image, and the
  // touching pixels of each lie within 8 cm of the other's plane.
  g.edges_.resize(static_cast<size_t>(count) * count);
  for (int a = 0; a < count; ++a) {
    for (int b = 0; b < count; ++b) g.edges_[a * count + b] = SurfaceEdge{a, b, false, 0.0};
  }
  std::vector<cv::Mat> near(count);
  std::vector<int> reach(count, 1);
  std::vector<cv::Rect> near_box(count);
  for (int a = 0; a < count; ++a) {
    const SurfaceNode& n = g.nodes_[a];
    if (n.points_B.size() < 3) continue;
    const double depth = (X.inverse() * n.centroid_B).z();
    reach[a] = std::clamp(static_cast<int>(0.06 * frame.intrinsics.fx / std::max(depth, 0.1)), 2, 60);
    // Dilate only around the surface's box.
    const int r = reach[a];
    near_box[a] = cv::Rect(n.bbox.x - r, n.bbox.y - r, n.bbox.width + 2 * r, n.bbox.height + 2 * r) & cv::Rect(0, 0, w, h);
    // Pixels within r of the surface: a distance transform costs the same for any r.
    cv::Mat outside(near_box[a].size(), CV_8UC1, cv::Scalar(255));
    for (const cv::Point& p : n.pixels) outside.at<unsigned char>(p.y - near_box[a].y, p.x - near_box[a].x) = 0;
    cv::Mat distance;
    cv::distanceTransform(outside, distance, cv::DIST_L2, 3);
    near[a] = distance <= r;
  }
  // touching[a][b]: pixels of b within a's reach and within 8 cm of a's plane.
  std::vector<int> touching(static_cast<size_t>(count) * count, 0);
  for (int b = 0; b < count; ++b) {
    for (size_t i = 0; i < g.nodes_[b].pixels.size(); ++i) {
      const cv::Point& p = g.nodes_[b].pixels[i];
      for (int a = 0; a < count; ++a) {
        if (a == b || near[a].empty() || !near_box[a].contains(p)) continue;
        if (!near[a].at<unsigned char>(p.y - near_box[a].y, p.x - near_box[a].x)) continue;
        const SurfaceNode& na = g.nodes_[a];
        if (std::abs((g.nodes_[b].points_B[i] - na.centroid_B).dot(na.normal_B)) > 0.08) continue;
        ++touching[a * count + b];
      }
    }
  }
  for (int a = 0; a < count; ++a) {
    for (int b = a + 1; b < count; ++b) {
      const int ab = touching[a * count + b], ba = touching[b * count + a];
      if (ab == 0 || ba == 0) continue;
      // The band of b near a is about reach[a] pixels wide: its length in pixels is ab / reach[a].
      const double za = (X.inverse() * g.nodes_[a].centroid_B).z(), zb = (X.inverse() * g.nodes_[b].centroid_B).z();
      const double length = 0.5 * (ab / static_cast<double>(reach[a]) * zb + ba / static_cast<double>(reach[b]) * za) /
                            frame.intrinsics.fx;
      const bool adjacent = std::min(ab, ba) >= 10;
      g.edges_[a * count + b] = SurfaceEdge{a, b, adjacent, length};
      g.edges_[b * count + a] = SurfaceEdge{b, a, adjacent, length};
    }
  }
  return g;
}

SceneGraph SceneGraph::FromParts(std::vector<SurfaceNode> nodes, const std::vector<SurfaceEdge>& edges, cv::Mat points_B) {
  SceneGraph g;
  const int n = static_cast<int>(nodes.size());
  g.nodes_ = std::move(nodes);
  for (int i = 0; i < n; ++i) g.nodes_[i].id = i;
  g.edges_.resize(static_cast<size_t>(n) * n);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) g.edges_[a * n + b] = SurfaceEdge{a, b, false, 0.0};
  }
  for (const SurfaceEdge& e : edges) {
    SEEKSIM_THROW_UNLESS(e.a >= 0 && e.b >= 0 && e.a < n && e.b < n, "FromParts: edge " << e.a << "-" << e.b << " out of range");
    g.edges_[e.a * n + e.b] = e;
    g.edges_[e.b * n + e.a] = SurfaceEdge{e.b, e.a, e.adjacent, e.shared_boundary};
  }
  g.points_B_ = points_B.empty() ? cv::Mat(1, 1, CV_32FC3, cv::Scalar::all(NAN)) : points_B;
  return g;
}

const SurfaceEdge& SceneGraph::edge(int a, int b) const {
  SEEKSIM_THROW_UNLESS(a >= 0 && b >= 0 && a < size() && b < size(), "SceneGraph::edge(" << a << ", " << b << ") out of range");
  return edges_[a * size() + b];
}

}  // namespace seeksim::detector::graph
