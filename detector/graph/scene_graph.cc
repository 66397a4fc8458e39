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

// Robust extent along a direction: the 1st to 99th percentile of projections.
double Extent(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& c, const Eigen::Vector3d& axis) {
  std::vector<double> t;
  t.reserve(points.size());
  for (const auto& p : points) t.push_back((p - c).dot(axis));
  const size_t lo = t.size() / 100, hi = t.size() - 1 - t.size() / 100;
  std::nth_element(t.begin(), t.begin() + lo, t.end());
  const double a = t[lo];
  std::nth_element(t.begin(), t.begin() + hi, t.end());
  return t[hi] - a;
}

}  // namespace

void PrincipalExtents(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d& centroid, Eigen::Vector3d& axis1,
                      Eigen::Vector3d& axis2, Eigen::Vector3d& normal, double& extent1, double& extent2) {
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
  extent1 = Extent(points, centroid, axis1);
  extent2 = Extent(points, centroid, axis2);
}

SceneGraph SceneGraph::Build(const sim::RgbdFrame& frame, const SegmentationOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const PlaneSegments segments = SegmentPlanes(frame, options);
  const double seg_ms = MsSince(t0);
  const auto t1 = std::chrono::steady_clock::now();
  SceneGraph g = FromLabels(frame, segments.labels, segments.count);
  g.segmentation_ms = seg_ms;
  g.build_ms = MsSince(t1);
  return g;
}

SceneGraph SceneGraph::FromLabels(const sim::RgbdFrame& frame, const cv::Mat& labels, int count) {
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
    PrincipalExtents(n.points_B, n.centroid_B, n.axis1_B, n.axis2_B, n.normal_B, n.extent1, n.extent2);
    if (n.normal_B.dot(camera - n.centroid_B) < 0) n.normal_B = -n.normal_B;
    cv::Mat mask = cv::Mat::zeros(h, w, CV_8UC1);
    for (const cv::Point& p : n.pixels) mask.at<unsigned char>(p) = 255;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    size_t best = 0;
    for (size_t c = 0; c < contours.size(); ++c) {
      if (cv::contourArea(contours[c]) > cv::contourArea(contours[best])) best = c;
    }
    if (!contours.empty()) n.contour = contours[best];
    n.bbox = cv::boundingRect(n.pixels);
  }
  // Edges: every pair; adjacency from pixels within 3 px of each other whose points are within 3 cm.
  g.edges_.resize(static_cast<size_t>(count) * count);
  for (int a = 0; a < count; ++a) {
    for (int b = 0; b < count; ++b) g.edges_[a * count + b] = SurfaceEdge{a, b, false, 0.0};
  }
  constexpr int kReach = 3;
  std::vector<int> touching(static_cast<size_t>(count) * count, 0);
  for (int v = kReach; v < h - kReach; ++v) {
    for (int u = kReach; u < w - kReach; ++u) {
      const int a = labels.at<int>(v, u);
      if (a < 0 || a >= count) continue;
      const cv::Vec3f& pa = g.points_B_.at<cv::Vec3f>(v, u);
      if (!std::isfinite(pa[0])) continue;
      bool seen[64] = {};
      for (int dv = -kReach; dv <= kReach; ++dv) {
        for (int du = -kReach; du <= kReach; ++du) {
          const int b = labels.at<int>(v + dv, u + du);
          if (b < 0 || b >= count || b == a || (b < 64 && seen[b])) continue;
          const cv::Vec3f& pb = g.points_B_.at<cv::Vec3f>(v + dv, u + du);
          if (!std::isfinite(pb[0]) || cv::norm(pa - pb) > 0.03) continue;
          if (b < 64) seen[b] = true;
          ++touching[a * count + b];
          // Each boundary pixel of a covers about depth / f metres of boundary.
          g.edges_[a * count + b].shared_boundary += frame.depth.at<float>(v, u) / frame.intrinsics.fx;
        }
      }
    }
  }
  for (int a = 0; a < count; ++a) {
    for (int b = a + 1; b < count; ++b) {
      // Symmetric: the boundary seen from both sides, averaged; every pixel
      // within kReach of the boundary counted, so divide by the band's width.
      const double length = 0.5 * (g.edges_[a * count + b].shared_boundary + g.edges_[b * count + a].shared_boundary) / kReach;
      const bool adjacent = touching[a * count + b] + touching[b * count + a] >= 5;
      g.edges_[a * count + b].shared_boundary = g.edges_[b * count + a].shared_boundary = length;
      g.edges_[a * count + b].adjacent = g.edges_[b * count + a].adjacent = adjacent;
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
