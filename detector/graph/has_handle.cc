#include "detector/graph/has_handle.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "detector/graph/constraint_params.h"

namespace seeksim::detector::graph {

HasHandleConstraint::HasHandleConstraint(const YAML::Node& e, const std::string& w)
    : by_colour_([&] {
        const std::string by = yaml::StringOr(e, "by", "depth", w);
        SEEKSIM_THROW_UNLESS(by == "depth" || by == "colour", w << ": field 'by' = '" << by << "' must be depth or colour");
        return by == "colour";
      }()),
      length_(internal::LengthRange(e, "length", w)),
      max_width_(internal::Length(e, "max_width", true, w)),
      margin_(internal::Length(e, "margin", false, w)) {
  if (by_colour_) {
    internal::CheckKeys(e, {"type", "by", "length", "max_width", "margin", "min_contrast", "direction"}, w);
    min_contrast_ = yaml::NumberOr(e, "min_contrast", 0.08, 0.01, 0.9, w);
    const std::string d = yaml::StringOr(e, "direction", "any", w);
    SEEKSIM_THROW_UNLESS(d == "any" || d == "vertical" || d == "horizontal",
                         w << ": field 'direction' = '" << d << "' must be any, vertical or horizontal");
    direction_ = d == "vertical" ? Direction::kVertical : d == "horizontal" ? Direction::kHorizontal : Direction::kAny;
  } else {
    internal::CheckKeys(e, {"type", "by", "offset", "length", "min_points", "max_width", "margin"}, w);
    offset_ = internal::LengthRange(e, "offset", w);
    min_points_ = yaml::IntegerIn(e, "min_points", 1, 1000000, w);
  }
}

std::optional<Eigen::Vector3d> HasHandleConstraint::FindHandle(const SceneGraph& g, const SurfaceNode& n) const {
  const std::vector<FoundHandle> found = by_colour_ ? ByColour(g, n, true) : ByDepth(g, n, true);
  if (found.empty()) return std::nullopt;
  return found.front().centre_B;
}

std::vector<FoundHandle> HasHandleConstraint::FindHandles(const SceneGraph& g, const SurfaceNode& n) const {
  return by_colour_ ? ByColour(g, n, false) : ByDepth(g, n, false);
}

std::vector<FoundHandle> HasHandleConstraint::ByDepth(const SceneGraph& g, const SurfaceNode& n, bool first_only) const {
  // Pixels around the surface's image box whose points stand off its plane.
  const cv::Mat& P = g.points_B();
  const cv::Rect grown = cv::Rect(n.bbox.x - n.bbox.width / 2, n.bbox.y - n.bbox.height / 4, n.bbox.width * 2,
                                  n.bbox.height * 3 / 2) &
                         cv::Rect(0, 0, P.cols, P.rows);
  // The face's in-plane horizontal and vertical directions: the handle is a
  // horizontal bar, so it may run past a (fragmented) face sideways by 10 cm,
  // but must stay `margin` inside it vertically (what stands at a box's foot,
  // such as the floor, is no handle).
  Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(n.normal_B);
  if (across.norm() < 1e-6) across = n.axis1_B;
  across.normalize();
  const Eigen::Vector3d up = n.normal_B.cross(across).normalized();
  double lo_up = INFINITY, hi_up = -INFINITY, lo_across = INFINITY, hi_across = -INFINITY;
  for (const Eigen::Vector3d& q : n.points_B) {
    const Eigen::Vector3d d = q - n.centroid_B;
    lo_up = std::min(lo_up, d.dot(up)), hi_up = std::max(hi_up, d.dot(up));
    lo_across = std::min(lo_across, d.dot(across)), hi_across = std::max(hi_across, d.dot(across));
  }
  cv::Mat mask = cv::Mat::zeros(grown.size(), CV_8UC1);
  for (int v = 0; v < grown.height; ++v) {
    for (int u = 0; u < grown.width; ++u) {
      const cv::Vec3f& p = P.at<cv::Vec3f>(grown.y + v, grown.x + u);
      if (!std::isfinite(p[0])) continue;
      const Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]) - n.centroid_B;
      if (!internal::In(d.dot(n.normal_B), offset_)) continue;
      const double a = d.dot(across), h = d.dot(up);
      if (h < lo_up + margin_ || h > hi_up - margin_ || a < lo_across - 0.1 || a > hi_across + 0.1) continue;
      mask.at<unsigned char>(v, u) = 255;
    }
  }
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  // Largest components first: a post or a speck must not stand in for the bar.
  std::vector<int> order;
  for (int c = 1; c < count; ++c) order.push_back(c);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return stats.at<int>(a, cv::CC_STAT_AREA) > stats.at<int>(b, cv::CC_STAT_AREA);
  });
  std::vector<FoundHandle> found;
  for (int c : order) {
    if (stats.at<int>(c, cv::CC_STAT_AREA) < min_points_) break;
    std::vector<Eigen::Vector3d> pts;
    for (int v = 0; v < labels.rows; ++v) {
      for (int u = 0; u < labels.cols; ++u) {
        if (labels.at<int>(v, u) != c) continue;
        const cv::Vec3f& p = P.at<cv::Vec3f>(grown.y + v, grown.x + u);
        pts.emplace_back(p[0], p[1], p[2]);
      }
    }
    Eigen::Vector3d centroid, a1, a2, normal;
    double e1 = 0, e2 = 0;
    PrincipalExtents(pts, centroid, a1, a2, normal, e1, e2);
    if (internal::In(e1, length_) && e2 <= max_width_) {
      found.push_back({centroid, cv::Point2d(grown.x + centroids.at<double>(c, 0), grown.y + centroids.at<double>(c, 1)), e1, e2});
      if (first_only) break;
    }
  }
  return found;
}

}  // namespace seeksim::detector::graph

namespace seeksim::detector::graph {
namespace {

// How far off its surface's plane a handle found by colour may stand (its median point): a bar's
// standoff (up to 7 cm) and the depth's noise and steps 4 m away.
constexpr double kMaxStandoff = 0.12;

// Where the ray through full-resolution pixel `px` meets the surface's plane, in the camera frame;
// nullopt when it runs (nearly) along the plane or behind the camera.
std::optional<Eigen::Vector3d> OnPlane(const sim::CameraIntrinsics& K, const Eigen::Vector3d& normal_C, double offset_C,
                                       const cv::Point2d& px) {
  const Eigen::Vector3d ray((px.x - K.cx) / K.fx, (px.y - K.cy) / K.fy, 1.0);
  const double along = normal_C.dot(ray);
  if (std::abs(along) < 1e-6) return std::nullopt;
  const double t = offset_C / along;
  if (!(t > 0)) return std::nullopt;
  return t * ray;
}

}  // namespace

std::vector<FoundHandle> HasHandleConstraint::ByColour(const SceneGraph& g, const SurfaceNode& n, bool first_only) const {
  std::vector<FoundHandle> found;
  const sim::SensorFrame& F = g.full_frame();
  const int step = g.grid_step();
  if (F.rgb.empty() || F.depth.empty() || n.pixels.empty()) return found;
  // The surface's plane in the camera frame, and its depth at its centroid.
  const Eigen::Isometry3d X_CB = F.X_BC.inverse();
  const Eigen::Vector3d normal_C = X_CB.linear() * n.normal_B, centroid_C = X_CB * n.centroid_B;
  const double offset_C = normal_C.dot(centroid_C);
  if (!(centroid_C.z() > 0)) return found;
  const double px_per_m = F.intrinsics.fx / centroid_C.z();

  // The surface's pixels at full resolution, its holes closed (a handle, a keyhole), `margin` in from
  // its outline, within its image box.
  const cv::Rect box = cv::Rect(n.bbox.x * step, n.bbox.y * step, n.bbox.width * step, n.bbox.height * step) &
                       cv::Rect(0, 0, F.rgb.cols, F.rgb.rows);
  if (box.empty()) return found;
  cv::Mat grid = cv::Mat::zeros(n.bbox.size(), CV_8UC1);
  for (const cv::Point& p : n.pixels) grid.at<unsigned char>(p.y - n.bbox.y, p.x - n.bbox.x) = 255;
  const int close = std::max(3, 2 * static_cast<int>(std::ceil(max_width_ * px_per_m / step)) + 1);
  cv::morphologyEx(grid, grid, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(close, close)));
  cv::Mat inside;
  cv::resize(grid, inside, cv::Size(n.bbox.width * step, n.bbox.height * step), 0, 0, cv::INTER_NEAREST);
  inside = inside(cv::Rect(0, 0, box.width, box.height)).clone();
  const int margin_px = static_cast<int>(std::ceil(margin_ * px_per_m));
  if (margin_px > 0) cv::erode(inside, inside, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * margin_px + 1, 2 * margin_px + 1)));

  // Darker than the local median brightness (a window three bar widths wide, so a bar does not
  // become its own background).
  cv::Mat grey;
  cv::cvtColor(F.rgb(box), grey, cv::COLOR_RGB2GRAY);
  const int window = std::clamp(2 * static_cast<int>(1.5 * max_width_ * px_per_m) + 1, 7, 31);
  cv::Mat background;
  cv::medianBlur(grey, background, window);
  auto darker = [&](int x, int y, double fraction) {  // by `fraction` of the contrast asked for
    const double bg = background.at<unsigned char>(y, x);
    return bg - grey.at<unsigned char>(y, x) > fraction * std::max(min_contrast_ * bg, 8.0);
  };
  cv::Mat dark = cv::Mat::zeros(grey.size(), CV_8UC1);
  for (int v = 0; v < grey.rows; ++v) {
    for (int u = 0; u < grey.cols; ++u) {
      if (darker(u, v, 1.0)) dark.at<unsigned char>(v, u) = 255;
    }
  }
  const double cos20 = std::cos(20 * M_PI / 180), sin20 = std::sin(20 * M_PI / 180);
  const cv::Point2d offset(box.x, box.y);
  auto brightness = [&](const cv::Point2d& p) {
    const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
    if (x < 0 || y < 0 || x >= grey.cols || y >= grey.rows || !inside.at<unsigned char>(y, x)) return -1.0;
    return static_cast<double>(grey.at<unsigned char>(y, x));
  };
  auto is_dark = [&](const cv::Point2d& p, double fraction) {  // -1: off the surface
    const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
    if (x < 0 || y < 0 || x >= grey.cols || y >= grey.rows || !inside.at<unsigned char>(y, x)) return -1;
    return darker(x, y, fraction) ? 1 : 0;
  };
  // A bar's pieces (a handle's feet, its shine) are joined along the direction it runs in, so
  // vertical and horizontal bars are looked for apart: a pair of vertical handles side by side stays
  // two.
  const int join = std::max(3, 2 * static_cast<int>(std::lround(0.015 * px_per_m)) + 1);
  for (const bool vertical_bars : {true, false}) {
    if (direction_ == (vertical_bars ? Direction::kHorizontal : Direction::kVertical)) continue;
    cv::Mat joined;
    cv::morphologyEx(dark, joined, cv::MORPH_CLOSE,
                     cv::getStructuringElement(cv::MORPH_RECT, vertical_bars ? cv::Size(1, join) : cv::Size(join, 1)));
    cv::Mat labels;
    const int count = cv::connectedComponents(joined, labels, 8, CV_32S);
    std::vector<std::vector<cv::Point>> blobs(count);
    for (int v = 0; v < labels.rows; ++v) {
      for (int u = 0; u < labels.cols; ++u) {
        if (const int c = labels.at<int>(v, u); c > 0) blobs[c].emplace_back(u, v);
      }
    }
    for (int c = 1; c < count; ++c) {
      const std::vector<cv::Point>& blob = blobs[c];
      if (blob.size() < 4) continue;
      bool on_surface = true;
      for (const cv::Point& p : blob) on_surface = on_surface && inside.at<unsigned char>(p.y, p.x);
      if (!on_surface) continue;
      // The blob's axis in the image (PCA of its pixels), its length and width in pixels.
      cv::Mat data(static_cast<int>(blob.size()), 2, CV_64F);
      for (size_t i = 0; i < blob.size(); ++i) data.at<double>(i, 0) = blob[i].x, data.at<double>(i, 1) = blob[i].y;
      const cv::PCA pca(data, cv::Mat(), cv::PCA::DATA_AS_ROW);
      const cv::Point2d mean(pca.mean.at<double>(0), pca.mean.at<double>(1));
      const cv::Point2d axis(pca.eigenvectors.at<double>(0, 0), pca.eigenvectors.at<double>(0, 1));
      const cv::Point2d across(-axis.y, axis.x);
      double lo = INFINITY, hi = -INFINITY, lo2 = INFINITY, hi2 = -INFINITY;
      for (const cv::Point& p : blob) {
        const cv::Point2d d = cv::Point2d(p) - mean;
        lo = std::min(lo, d.dot(axis)), hi = std::max(hi, d.dot(axis));
        lo2 = std::min(lo2, d.dot(across)), hi2 = std::max(hi2, d.dot(across));
      }
      // Its width is that of its middle cross-sections (the median over its length), not of its
      // feet: a bar handle stands on two mounts that widen its ends.
      std::vector<int> section(static_cast<size_t>(std::lround(hi - lo)) + 1, 0);
      for (const cv::Point& p : blob) ++section[static_cast<size_t>(std::lround((cv::Point2d(p) - mean).dot(axis) - lo))];
      std::nth_element(section.begin(), section.begin() + section.size() / 2, section.end());
      const double length_px = hi - lo + 1, width_px = std::max(1, section[section.size() / 2]);
      if (length_px < 3 * width_px) continue;
      // Measured on the plane: the rays through its ends and its middle meet it.
      const auto a = OnPlane(F.intrinsics, normal_C, offset_C, offset + mean + axis * lo);
      const auto b = OnPlane(F.intrinsics, normal_C, offset_C, offset + mean + axis * hi);
      const auto m = OnPlane(F.intrinsics, normal_C, offset_C, offset + mean);
      if (!a || !b || !m) continue;
      const double length = (*b - *a).norm(), width = width_px * m->z() / F.intrinsics.fx;
      if (!internal::In(length, length_) || width > max_width_) continue;
      const double vertical = std::abs((F.X_BC.linear() * (*b - *a)).normalized().z());
      if (vertical_bars ? vertical < cos20 : vertical > sin20) continue;
      // On the surface: a handle stands a few centimetres off its door (whatever the depth's steps),
      // a chair's dark post in front of a wall half a metre or more.
      std::vector<double> standoff;
      for (const cv::Point& p : blob) {
        const float z = F.depth.at<float>(box.y + p.y, box.x + p.x);
        if (!std::isfinite(z)) continue;
        const Eigen::Vector3d q = F.intrinsics.Backproject(box.x + p.x, box.y + p.y, z);
        standoff.push_back(offset_C - normal_C.dot(q));
      }
      // Most of it must have depth: what has none is nearer than the sensor's range or a hole.
      if (standoff.size() < blob.size() / 2) continue;
      std::nth_element(standoff.begin(), standoff.begin() + standoff.size() / 2, standoff.end());
      if (std::abs(standoff[standoff.size() / 2]) > kMaxStandoff) continue;
      // Darker than the door on both sides along most of its length: the darker side of a step (a
      // frame's edge, a shadow's) is not.
      int flanked = 0, along = 0;
      for (double t = lo; t <= hi; t += 1) {
        const cv::Point2d centre = mean + axis * t;
        double bar = 255;
        for (double w = lo2; w <= hi2; w += 1) {
          const double l = brightness(centre + across * w);
          if (l >= 0) bar = std::min(bar, l);
        }
        const double left = brightness(centre + across * (lo2 - 2)), right = brightness(centre + across * (hi2 + 2));
        if (left < 0 || right < 0) continue;
        ++along;
        const double needed = std::max(min_contrast_ * std::min(left, right), 8.0);
        flanked += left - bar > needed && right - bar > needed ? 1 : 0;
      }
      if (along == 0 || flanked < 0.6 * along) continue;
      // Alone: the line it lies on does not run on past both its ends, nor far past one (out to its
      // length again, counting pixels darker by half the contrast; a keyhole beside one end is short).
      double beyond[2] = {0, 0};
      for (int end = 0; end < 2; ++end) {
        int dark_count = 0, seen = 0;
        for (double t = 2; t <= length_px + 2; t += 1) {
          const double at = end ? hi + t : lo - t;
          int best = -1;
          for (int side = -1; side <= 1; ++side) best = std::max(best, is_dark(mean + axis * at + across * side, 0.5));
          if (best < 0) continue;
          ++seen;
          dark_count += best;
        }
        beyond[end] = seen ? static_cast<double>(dark_count) / seen : 0;
      }
      if (std::min(beyond[0], beyond[1]) > 0.2 || std::max(beyond[0], beyond[1]) > 0.6) continue;
      found.push_back({F.X_BC * *m, offset + mean, length, width});
    }
  }
  std::sort(found.begin(), found.end(), [](const FoundHandle& x, const FoundHandle& y) { return x.length * x.width > y.length * y.width; });
  if (first_only && found.size() > 1) found.resize(1);
  return found;
}

}  // namespace seeksim::detector::graph
