#include "sim/lens_distortion.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <utility>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"

namespace seeksim::sim {
namespace {

// A remapping table for cv::remap: for each output pixel, the source pixel.
struct Maps {
  cv::Mat x, y;              // CV_32FC1
  CameraIntrinsics camera;   // of the output image
  cv::Mat fixed, fraction;   // the same in OpenCV's fixed point (CV_16SC2, CV_16UC1): remaps twice as fast
  cv::Mat nearest;           // the same rounded to whole pixels (CV_16SC2), for nearest-neighbour remaps
  // The same as each output pixel's source index (y * cols + x) in an image of the map's own size,
  // -1 outside it (CV_32SC1): the depth and label images are gathered through it in one pass.
  cv::Mat source;
};

Maps WithFixedPoint(Maps m) {
  cv::convertMaps(m.x, m.y, m.fixed, m.fraction, CV_16SC2);
  cv::Mat unused;
  cv::convertMaps(m.x, m.y, m.nearest, unused, CV_16SC2, true);  // rounds as a float map's INTER_NEAREST does
  m.source.create(m.nearest.size(), CV_32SC1);
  const int cols = m.nearest.cols, rows = m.nearest.rows;
  for (int v = 0; v < rows; ++v) {
    const cv::Vec2s* p = m.nearest.ptr<cv::Vec2s>(v);
    int* s = m.source.ptr<int>(v);
    for (int u = 0; u < cols; ++u) s[u] = p[u][0] >= 0 && p[u][0] < cols && p[u][1] >= 0 && p[u][1] < rows ? p[u][1] * cols + p[u][0] : -1;
  }
  return m;
}

using MapKey = std::array<double, 12>;

MapKey KeyOf(int kind, const CameraIntrinsics& k, const LensDistortion& d) {
  return {static_cast<double>(kind), static_cast<double>(k.width), static_cast<double>(k.height), k.fx, k.fy, k.cx, k.cy,
          d.k1, d.k2, d.p1, d.p2, d.k3};
}

// The tables last used (a closed loop uses one camera at one size, a sweep a few).
std::shared_ptr<const Maps> Cached(const MapKey& key, Maps (*make)(const CameraIntrinsics&, const LensDistortion&),
                                   const CameraIntrinsics& k, const LensDistortion& d) {
  static std::mutex mutex;
  static std::vector<std::pair<MapKey, std::shared_ptr<const Maps>>> cache;
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& [cached_key, maps] : cache) {
      if (cached_key == key) return maps;
    }
  }
  auto maps = std::make_shared<const Maps>(WithFixedPoint(make(k, d)));
  std::lock_guard<std::mutex> lock(mutex);
  if (cache.size() >= 8) cache.erase(cache.begin());
  cache.emplace_back(key, maps);
  return maps;
}

// Where the ray of distorted pixel (u, v) of camera `out` meets the pinhole render of focal `f`
// and the same principal point.
Eigen::Vector2d RenderPixel(const CameraIntrinsics& out, double f_x, double f_y, double u, double v) {
  const Eigen::Vector2d xy = out.distortion.Undistort({(u - out.cx) / out.fx, (v - out.cy) / out.fy});
  return {f_x * xy.x() + out.cx, f_y * xy.y() + out.cy};
}

// Distorted camera (key's intrinsics, with the distortion) -> render pixel.
Maps DistortMaps(const CameraIntrinsics& render, const LensDistortion& d) {
  CameraIntrinsics out = DistortedIntrinsics(render, d);
  Maps m{cv::Mat(render.height, render.width, CV_32FC1), cv::Mat(render.height, render.width, CV_32FC1), out, cv::Mat(), cv::Mat(), cv::Mat(), cv::Mat()};
  for (int v = 0; v < render.height; ++v) {
    float* mx = m.x.ptr<float>(v);
    float* my = m.y.ptr<float>(v);
    for (int u = 0; u < render.width; ++u) {
      const Eigen::Vector2d p = RenderPixel(out, render.fx, render.fy, u, v);
      mx[u] = static_cast<float>(p.x());
      my[u] = static_cast<float>(p.y());
    }
  }
  return m;
}

// Pinhole pixel of the frame's K -> its distorted pixel.
Maps UndistortMaps(const CameraIntrinsics& k, const LensDistortion& d) {
  CameraIntrinsics pinhole = k;
  pinhole.distortion = {};
  Maps m{cv::Mat(k.height, k.width, CV_32FC1), cv::Mat(k.height, k.width, CV_32FC1), pinhole, cv::Mat(), cv::Mat(), cv::Mat(), cv::Mat()};
  for (int v = 0; v < k.height; ++v) {
    float* mx = m.x.ptr<float>(v);
    float* my = m.y.ptr<float>(v);
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector2d p = d.Distort({(u - k.cx) / k.fx, (v - k.cy) / k.fy});
      mx[u] = static_cast<float>(k.fx * p.x() + k.cx);
      my[u] = static_cast<float>(k.fy * p.y() + k.cy);
    }
  }
  return m;
}

void CheckFinite(const LensDistortion& d) {
  for (double c : d.coefficients()) SEEKSIM_THROW_UNLESS(std::isfinite(c), "lens distortion coefficient " << c << " is not finite");
}

// An image remapped nearest, and the value of its pixels whose source lies outside.
struct NearestImage {
  cv::Mat* image;
  double outside;  // NaN for depth, -1 for labels
};

// Each non-empty image replaced by its nearest-neighbour remap through `m`, as cv::remap with
// INTER_NEAREST and BORDER_CONSTANT gives it, all in one pass over the map where they are 4-byte
// single-channel images of the map's size (depth and labels always are), else one cv::remap each.
void RemapNearest(const Maps& m, const std::vector<NearestImage>& images) {
  std::vector<NearestImage> gathered;
  for (const NearestImage& n : images) {
    if (!n.image || n.image->empty()) continue;
    const bool word = (n.image->type() == CV_32FC1 || n.image->type() == CV_32SC1) && n.image->isContinuous();
    if (word && n.image->size() == m.source.size()) {
      gathered.push_back(n);
      continue;
    }
    cv::Mat out;
    cv::remap(*n.image, out, m.nearest, cv::Mat(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar::all(n.outside));
    *n.image = out;
  }
  if (gathered.empty()) return;
  std::vector<cv::Mat> out(gathered.size());
  std::vector<std::uint32_t> outside(gathered.size());
  for (size_t i = 0; i < gathered.size(); ++i) {
    out[i].create(m.source.size(), gathered[i].image->type());
    const float as_float = static_cast<float>(gathered[i].outside);
    const std::int32_t as_int = static_cast<std::int32_t>(std::isnan(gathered[i].outside) ? 0 : gathered[i].outside);
    std::memcpy(&outside[i], gathered[i].image->type() == CV_32FC1 ? static_cast<const void*>(&as_float) : &as_int, 4);
  }
  cv::parallel_for_(cv::Range(0, m.source.rows), [&](const cv::Range& rows) {
    for (size_t i = 0; i < gathered.size(); ++i) {
      const std::uint32_t* in = gathered[i].image->ptr<std::uint32_t>();
      for (int v = rows.start; v < rows.end; ++v) {
        const int* s = m.source.ptr<int>(v);
        std::uint32_t* o = out[i].ptr<std::uint32_t>(v);
        for (int u = 0; u < m.source.cols; ++u) o[u] = s[u] >= 0 ? in[s[u]] : outside[i];
      }
    }
  });
  for (size_t i = 0; i < gathered.size(); ++i) *gathered[i].image = out[i];
}

cv::Mat RemapLinear(const cv::Mat& image, const Maps& m, int border, const cv::Scalar& outside = {}) {
  cv::Mat out;
  cv::remap(image, out, m.fixed, m.fraction, cv::INTER_LINEAR, border, outside);
  return out;
}

}  // namespace

double LensFocalScale(const CameraIntrinsics& render, const LensDistortion& d) {
  CheckFinite(d);
  SEEKSIM_THROW_UNLESS(render.width > 0 && render.height > 0 && render.fx > 0 && render.fy > 0,
                       "intrinsics " << render.width << "x" << render.height << " fx " << render.fx << " fy " << render.fy
                                     << " are not a camera's");
  if (!d.any()) return 1.0;
  // True when every border pixel of the distorted camera with focal scale s sees a ray inside the render.
  auto inside = [&](double s) {
    CameraIntrinsics out = render;
    out.fx *= s;
    out.fy *= s;
    out.distortion = d;
    auto ok = [&](double u, double v) {
      const Eigen::Vector2d p = RenderPixel(out, render.fx, render.fy, u, v);
      return p.x() >= -0.5 && p.y() >= -0.5 && p.x() <= render.width - 0.5 && p.y() <= render.height - 0.5;
    };
    const double w = render.width - 1, h = render.height - 1;
    const int n = 64;
    for (int i = 0; i <= n; ++i) {
      const double a = w * i / n, b = h * i / n;
      if (!ok(a, 0) || !ok(a, h) || !ok(0, b) || !ok(w, b)) return false;
    }
    return true;
  };
  if (inside(1.0)) return 1.0;
  double lo = 1.0, hi = 4.0;
  SEEKSIM_THROW_UNLESS(inside(hi), "lens distortion (" << d.k1 << ", " << d.k2 << ", " << d.p1 << ", " << d.p2 << ", " << d.k3
                                                       << ") folds the image over: no field of view fits the render");
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (inside(mid) ? hi : lo) = mid;
  }
  return hi;
}

CameraIntrinsics DistortedIntrinsics(const CameraIntrinsics& render, const LensDistortion& d) {
  const double s = LensFocalScale(render, d);
  CameraIntrinsics out = render;
  out.fx *= s;
  out.fy *= s;
  out.distortion = d;
  return out;
}

void ApplyLensDistortion(const LensDistortion& d, SensorFrame& frame, const std::vector<cv::Mat*>& labels) {
  SEEKSIM_THROW_UNLESS(!frame.intrinsics.distortion.any(), "frame of camera '" << frame.camera << "' is distorted already");
  CheckFinite(d);
  if (!d.any()) return;
  const std::shared_ptr<const Maps> m = Cached(KeyOf(0, frame.intrinsics, d), DistortMaps, frame.intrinsics, d);
  if (!frame.rgb.empty()) {
    frame.rgb = RemapLinear(frame.rgb, *m, cv::BORDER_REPLICATE);
  }
  std::vector<NearestImage> nearest = {{&frame.depth, NAN}};
  for (cv::Mat* l : labels) nearest.push_back({l, -1});
  RemapNearest(*m, nearest);
  frame.intrinsics = m->camera;
}

SensorFrame Undistorted(const SensorFrame& frame) {
  if (!frame.intrinsics.distortion.any()) return frame;
  const LensDistortion& d = frame.intrinsics.distortion;
  CheckFinite(d);
  const std::shared_ptr<const Maps> m = Cached(KeyOf(1, frame.intrinsics, d), UndistortMaps, frame.intrinsics, d);
  SensorFrame out = frame;
  if (!frame.rgb.empty()) out.rgb = RemapLinear(frame.rgb, *m, cv::BORDER_CONSTANT, cv::Scalar(0, 0, 0));
  RemapNearest(*m, {{&out.depth, NAN}});
  out.intrinsics = m->camera;
  return out;
}

RgbdFrame Undistorted(const RgbdFrame& frame) {
  if (!frame.intrinsics.distortion.any()) return frame;
  RgbdFrame out = frame;
  static_cast<SensorFrame&>(out) = Undistorted(static_cast<const SensorFrame&>(frame));
  const std::shared_ptr<const Maps> m = Cached(KeyOf(1, frame.intrinsics, frame.intrinsics.distortion), UndistortMaps, frame.intrinsics,
                                               frame.intrinsics.distortion);
  RemapNearest(*m, {{&out.geom_labels, -1}, {&out.body_labels, -1}});
  return out;
}

}  // namespace seeksim::sim
