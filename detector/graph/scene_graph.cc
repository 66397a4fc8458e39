#include "detector/graph/scene_graph.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"
#include "sim/lens_distortion.h"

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

// The steps of PrincipalExtents, so a graph can stop after any of them.
Eigen::Vector3d Centroid(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points) centroid += p;
  return centroid / static_cast<double>(points.size());
}

void Axes(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& centroid, Eigen::Vector3d& axis1,
          Eigen::Vector3d& axis2, Eigen::Vector3d& normal) {
  // The six distinct sums of the scatter matrix (the same products, in the same order, as the full outer
  // product would add: a third of the work on the largest surfaces).
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  for (const auto& p : points) {
    const double x = p.x() - centroid.x(), y = p.y() - centroid.y(), z = p.z() - centroid.z();
    xx += x * x, xy += x * y, xz += x * z, yy += y * y, yz += y * z, zz += z * z;
  }
  Eigen::Matrix3d cov;
  cov << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);  // ascending eigenvalues
  normal = eig.eigenvectors().col(0);
  axis2 = eig.eigenvectors().col(1);
  axis1 = eig.eigenvectors().col(2);
}

void Extents(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& centroid, const Eigen::Vector3d& axis1,
             const Eigen::Vector3d& axis2, double& extent1, double& extent2, Eigen::Vector3d* centre) {
  double m1 = 0, m2 = 0;
  extent1 = Extent(points, centroid, axis1, &m1);
  extent2 = Extent(points, centroid, axis2, &m2);
  if (centre) *centre = centroid + m1 * axis1 + m2 * axis2;
}

}  // namespace

namespace feature {
unsigned WithDependencies(unsigned f) {
  if (f & kExtents) f |= kPlane;
  if (f & (kPlane | kBand)) f |= kCentroid;
  return f;
}
}  // namespace feature

void PrincipalExtents(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d& centroid, Eigen::Vector3d& axis1,
                      Eigen::Vector3d& axis2, Eigen::Vector3d& normal, double& extent1, double& extent2,
                      Eigen::Vector3d* centre) {
  SEEKSIM_THROW_UNLESS(points.size() >= 3, "PrincipalExtents: " << points.size() << " points");
  centroid = Centroid(points);
  Axes(points, centroid, axis1, axis2, normal);
  Extents(points, centroid, axis1, axis2, extent1, extent2, centre);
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

cv::Mat UpsampleLabels(const cv::Mat& labels, cv::Size size, int step) {
  SEEKSIM_THROW_UNLESS(step >= 1 && !labels.empty() && labels.type() == CV_32SC1,
                       "UpsampleLabels: step " << step << " must be >= 1 and the labels a non-empty CV_32SC1 image");
  cv::Mat full(size, CV_32SC1);
  for (int r = 0; r < size.height; ++r) {
    for (int c = 0; c < size.width; ++c) full.at<int>(r, c) = labels.at<int>(std::min(r / step, labels.rows - 1), std::min(c / step, labels.cols - 1));
  }
  return full;
}

GridSegmentation SegmentOnGrid(const sim::SensorFrame& full, const SegmentationOptions& given) {
  if (full.intrinsics.distortion.any()) return SegmentOnGrid(sim::Undistorted(full), given);
  given.Validate();
  SEEKSIM_THROW_UNLESS(!full.depth.empty(), "segmentation: frame of camera '" << full.camera << "' has no depth");
  GridSegmentation g;
  g.options = given.ForWidth(full.depth.cols);
  const auto t0 = std::chrono::steady_clock::now();
  g.frame = Subsample(full, g.options.downsample);
  g.planes = SegmentPlanes(g.frame, g.options.OnDownsampledGrid());
  g.ms = MsSince(t0);
  return g;
}

SceneGraph SceneGraph::Build(const sim::SensorFrame& full, const SegmentationOptions& given) {
  // A calibrated lens's frame is seen as the pinhole image of its K.
  if (full.intrinsics.distortion.any()) return Build(sim::Undistorted(full), given);
  given.Validate();
  SEEKSIM_THROW_UNLESS(!full.depth.empty(), "SceneGraph: frame of camera '" << full.camera << "' has no depth");
  const GridSegmentation grid = SegmentOnGrid(full, given);
  const auto t1 = std::chrono::steady_clock::now();
  SceneGraph g = FromLabels(grid.frame, grid.planes.labels, grid.planes.count);
  g.AttachFullFrame(full, grid.options.downsample);
  g.segmentation_ms = grid.ms;
  g.build_ms = MsSince(t1);
  return g;
}

void SceneGraph::AttachFullFrame(const sim::SensorFrame& full, int step) {
  SEEKSIM_THROW_UNLESS(step >= 1 && full.depth.cols >= labels_.cols * step - (step - 1) && full.depth.rows >= labels_.rows * step - (step - 1),
                       "SceneGraph: a full frame of " << full.depth.cols << "x" << full.depth.rows << " does not fit a grid of "
                                                      << labels_.cols << "x" << labels_.rows << " at step " << step);
  full_frame_ = full;
  grid_step_ = step;
}

SceneGraph SceneGraph::FromLabels(const sim::SensorFrame& frame, const cv::Mat& labels, int count) {
  SEEKSIM_THROW_UNLESS(labels.type() == CV_32SC1 && labels.size() == frame.depth.size(),
                       "SceneGraph: labels must be int32 of the frame's size");
  SceneGraph g;
  g.labels_ = labels.clone();
  g.full_frame_ = frame;
  g.X_BC_ = frame.X_BC;
  g.fx_ = frame.intrinsics.fx;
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
  for (SurfaceNode& n : g.nodes_) {
    if (!n.pixels.empty()) n.bbox = cv::boundingRect(n.pixels);
  }
  g.edges_.resize(static_cast<size_t>(count) * count);
  for (int a = 0; a < count; ++a) {
    for (int b = 0; b < count; ++b) g.edges_[a * count + b] = SurfaceEdge{a, b, false, 0.0};
  }
  g.ForgetFeatures();
  return g;
}

void SceneGraph::ForgetFeatures() const {
  have_.assign(nodes_.size(), built_);
  counts_ = FeatureCounts{};
  if (built_ == feature::kAll) return;  // given whole (FromParts): nothing to recompute from
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector3d unknown(nan, nan, nan);
  for (SurfaceNode& n : nodes_) {
    // NaN until computed: a constraint that reads a feature it did not ask for fails every check.
    n.centroid_B = n.centre_B = n.normal_B = n.axis1_B = n.axis2_B = unknown;
    n.extent1 = n.extent2 = nan;
    n.contour.clear();
  }
  band_.assign(nodes_.size(), cv::Mat());
  if (!edges_built_) {
    measured_.assign(edges_.size(), 0);
    for (SurfaceEdge& e : edges_) e.adjacent = false, e.shared_boundary = 0;
  }
}

void SceneGraph::Compute(int s, unsigned wanted) const {
  const unsigned missing = feature::WithDependencies(wanted) & ~have_[s];
  if (!missing) return;
  SurfaceNode& n = nodes_[s];
  have_[s] |= missing;
  // A surface of fewer than 3 points has no plane: its features keep their defaults.
  if (n.points_B.size() < 3) {
    if (missing & (feature::kCentroid | feature::kPlane | feature::kExtents)) {
      n.centroid_B = n.centre_B = Eigen::Vector3d::Zero();
      n.normal_B = Eigen::Vector3d::UnitZ();
      n.axis1_B = Eigen::Vector3d::UnitX();
      n.axis2_B = Eigen::Vector3d::UnitY();
      n.extent1 = n.extent2 = 0;
    }
    return;
  }
  auto count = [&](unsigned f) { ++counts_.node[std::countr_zero(f)]; };
  if (missing & feature::kCentroid) {
    n.centroid_B = Centroid(n.points_B);
    count(feature::kCentroid);
  }
  if (missing & feature::kPlane) {
    Axes(n.points_B, n.centroid_B, n.axis1_B, n.axis2_B, n.normal_B);
    if (n.normal_B.dot(X_BC_.translation() - n.centroid_B) < 0) n.normal_B = -n.normal_B;
    count(feature::kPlane);
  }
  if (missing & feature::kExtents) {
    Extents(n.points_B, n.centroid_B, n.axis1_B, n.axis2_B, n.extent1, n.extent2, &n.centre_B);
    count(feature::kExtents);
  }
  if (missing & feature::kContour) {
    // Contour on the surface's own box (offset back to image coordinates), every boundary pixel: lifting
    // a dense outline onto the plane stays faithful where some boundary pixels have no depth.
    cv::Mat mask = cv::Mat::zeros(n.bbox.size(), CV_8UC1);
    for (const cv::Point& p : n.pixels) mask.at<unsigned char>(p.y - n.bbox.y, p.x - n.bbox.x) = 255;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, n.bbox.tl());
    size_t best = 0;
    for (size_t c = 0; c < contours.size(); ++c) {
      if (cv::contourArea(contours[c]) > cv::contourArea(contours[best])) best = c;
    }
    if (!contours.empty()) n.contour = contours[best];
    count(feature::kContour);
  }
  if (missing & feature::kBand) {
    // Pixels within Reach of the surface, on its grown box: a distance transform costs the same for any reach.
    const cv::Rect box = BandBox(s);
    cv::Mat outside(box.size(), CV_8UC1, cv::Scalar(255));
    for (const cv::Point& p : n.pixels) outside.at<unsigned char>(p.y - box.y, p.x - box.x) = 0;
    cv::Mat distance;
    cv::distanceTransform(outside, distance, cv::DIST_L2, 3);
    band_[s] = distance <= Reach(s);
    count(feature::kBand);
  }
}

const SurfaceNode& SceneGraph::node(int s, unsigned features) const {
  SEEKSIM_THROW_UNLESS(s >= 0 && s < size(), "SceneGraph::node(" << s << ") out of range");
  Compute(s, features);
  return nodes_[s];
}

const std::vector<SurfaceNode>& SceneGraph::nodes() const {
  for (int s = 0; s < size(); ++s) Compute(s, feature::kAll);
  return nodes_;
}

// Two surfaces are adjacent when each comes within Reach (about 6 cm at the surface's depth, so a
// dropout band or a lip between them does not separate them) of the other in the image, and the
// touching pixels of each lie within 8 cm of the other's plane.
int SceneGraph::Reach(int s) const {
  const double depth = (X_BC_.inverse() * node(s, feature::kCentroid).centroid_B).z();
  return std::clamp(static_cast<int>(0.06 * fx_ / std::max(depth, 0.1)), 2, 60);
}

cv::Rect SceneGraph::BandBox(int s) const {
  const cv::Rect& b = nodes_[s].bbox;
  const int r = Reach(s);
  return cv::Rect(b.x - r, b.y - r, b.width + 2 * r, b.height + 2 * r) & cv::Rect(0, 0, labels_.cols, labels_.rows);
}

bool SceneGraph::MayTouch(int a, int b) const {
  if (a == b || nodes_[a].points_B.size() < 3 || nodes_[b].points_B.size() < 3) return false;
  return (BandBox(a) & nodes_[b].bbox).area() > 0 && (BandBox(b) & nodes_[a].bbox).area() > 0;
}

const SurfaceEdge& SceneGraph::edge(int a, int b) const {
  SEEKSIM_THROW_UNLESS(a >= 0 && b >= 0 && a < size() && b < size(), "SceneGraph::edge(" << a << ", " << b << ") out of range");
  const int n = size();
  SurfaceEdge& e = edges_[a * n + b];
  if (edges_built_ || measured_[a * n + b]) return e;
  measured_[a * n + b] = measured_[b * n + a] = 1;
  if (!MayTouch(a, b)) return e;
  ++counts_.adjacency;
  // touching(p, q): pixels of q within p's band and within 8 cm of p's plane.
  auto touching = [&](int p, int q) {
    const SurfaceNode& np = node(p, feature::kPlane | feature::kBand);
    const SurfaceNode& nq = nodes_[q];
    const cv::Rect box = BandBox(p);
    int count = 0;
    for (size_t i = 0; i < nq.pixels.size(); ++i) {
      const cv::Point& px = nq.pixels[i];
      if (!box.contains(px) || !band_[p].at<unsigned char>(px.y - box.y, px.x - box.x)) continue;
      if (std::abs((nq.points_B[i] - np.centroid_B).dot(np.normal_B)) > 0.08) continue;
      ++count;
    }
    return count;
  };
  const int ab = touching(a, b), ba = touching(b, a);
  if (ab == 0 || ba == 0) return e;
  // The band of b near a is about Reach(a) pixels wide: its length in pixels is ab / Reach(a).
  const double za = (X_BC_.inverse() * nodes_[a].centroid_B).z(), zb = (X_BC_.inverse() * nodes_[b].centroid_B).z();
  const double length = 0.5 * (ab / static_cast<double>(Reach(a)) * zb + ba / static_cast<double>(Reach(b)) * za) / fx_;
  const bool adjacent = std::min(ab, ba) >= 10;
  e = SurfaceEdge{a, b, adjacent, length};
  edges_[b * n + a] = SurfaceEdge{b, a, adjacent, length};
  return e;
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
  // The labels from the nodes' pixels (those inside the points' grid), -1 elsewhere.
  g.labels_ = cv::Mat(g.points_B_.size(), CV_32SC1, cv::Scalar(-1));
  for (const SurfaceNode& node : g.nodes_) {
    for (const cv::Point& p : node.pixels) {
      if (p.x >= 0 && p.y >= 0 && p.x < g.labels_.cols && p.y < g.labels_.rows) g.labels_.at<int>(p) = node.id;
    }
  }
  g.built_ = feature::kAll;
  g.edges_built_ = true;
  g.ForgetFeatures();
  return g;
}


}  // namespace seeksim::detector::graph
