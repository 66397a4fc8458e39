#include "sim/sensor_noise.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/core.hpp>
#include <tbb/parallel_for.h>

#include "sim/check.h"

namespace seeksim::sim {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

// True where a 4-neighbour is farther than (1 + jump) times this pixel's
// depth or invalid: the shadowed side of an occluding edge.
bool AtEdge(const cv::Mat& depth, int u, int v, double jump) {
  const float z = depth.at<float>(v, u);
  const int du[] = {1, -1, 0, 0}, dv[] = {0, 0, 1, -1};
  for (int i = 0; i < 4; ++i) {
    const int uu = u + du[i], vv = v + dv[i];
    if (uu < 0 || vv < 0 || uu >= depth.cols || vv >= depth.rows) continue;
    const float zn = depth.at<float>(vv, uu);
    if (!std::isfinite(zn) || std::abs(zn - z) > jump * z) return true;
  }
  return false;
}

// Cosine of the angle between the surface normal (from neighbouring back-projected points) and the
// viewing ray; NaN where the neighbourhood is incomplete.
double IncidenceCosine(const cv::Mat& depth, const CameraIntrinsics& k, int u, int v) {
  if (u + 1 >= depth.cols || v + 1 >= depth.rows) return NAN;
  const float z = depth.at<float>(v, u), zu = depth.at<float>(v, u + 1),
              zv = depth.at<float>(v + 1, u);
  if (!std::isfinite(zu) || !std::isfinite(zv)) return NAN;
  const Eigen::Vector3d p = k.Backproject(u, v, z);
  const Eigen::Vector3d n = (k.Backproject(u + 1, v, zu) - p).cross(k.Backproject(u, v + 1, zv) - p);
  const double norm = n.norm() * p.norm();
  if (norm <= 0) return NAN;
  return std::min(1.0, std::abs(n.dot(p)) / norm);
}

}  // namespace

std::vector<double> LateralKernel(double length_px) {
  if (!(length_px > 0)) return {1.0};
  const int half = static_cast<int>(std::ceil(6 * length_px));
  std::vector<double> h(2 * half + 1);
  double sum = 0;
  for (int n = -half; n <= half; ++n) sum += h[n + half] = std::exp(-std::abs(n) / length_px);
  for (double& x : h) x /= sum;
  return h;
}

double LateralCorrelation(const std::vector<double>& h, int d) {
  double c = 0, c0 = 0;
  for (size_t n = 0; n < h.size(); ++n) {
    c0 += h[n] * h[n];
    if (n + d < h.size()) c += h[n] * h[n + d];
  }
  return c / c0;
}

namespace {

// One pass of the lateral smoothing along rows (or, transposed, columns): within each run of valid
// pixels without an edge (clean depth jumping by more than `jump` relative), the two-sided
// exponential average sum_m a^|n-m| z_m / sum_m a^|n-m|, by a forward and a backward recursion.
void SmoothRuns(cv::Mat& depth, const cv::Mat& clean, double length_px, double jump) {
  const double a = std::exp(-1.0 / length_px);
  tbb::parallel_for(0, depth.rows, [&](int v) {
    std::vector<double> fz, fw, bz, bw;
    double* z = depth.ptr<double>(v);
    const float* c = clean.ptr<float>(v);
    for (int start = 0; start < depth.cols;) {
      if (!std::isfinite(z[start])) {
        ++start;
        continue;
      }
      int end = start + 1;
      while (end < depth.cols && std::isfinite(z[end]) &&
             !(jump > 0 && std::abs(c[end] - c[end - 1]) > jump * std::min(c[end], c[end - 1]))) {
        ++end;
      }
      const int n = end - start;
      fz.assign(n, 0), fw.assign(n, 0), bz.assign(n, 0), bw.assign(n, 0);
      for (int i = 0; i < n; ++i) {
        fz[i] = z[start + i] + (i ? a * fz[i - 1] : 0);
        fw[i] = 1 + (i ? a * fw[i - 1] : 0);
      }
      for (int i = n - 1; i >= 0; --i) {
        bz[i] = z[start + i] + (i + 1 < n ? a * bz[i + 1] : 0);
        bw[i] = 1 + (i + 1 < n ? a * bw[i + 1] : 0);
      }
      for (int i = 0; i < n; ++i) z[start + i] = (fz[i] + bz[i] - z[start + i]) / (fw[i] + bw[i] - 1);
      start = end;
    }
  });
}

}  // namespace

namespace {

void Apply(const SensorNoiseOptions& o, std::mt19937_64& rng, SensorFrame& frame, ColourCameraState* state,
           const std::vector<cv::Mat*>& labels) {
  o.Validate();
  // A colour-only camera's frame has no depth: it gets the colour noise alone.
  SEEKSIM_THROW_UNLESS(!frame.depth.empty() || !frame.rgb.empty(), "frame of camera '" << frame.camera << "' has no image");
  SEEKSIM_THROW_UNLESS(frame.depth.empty() || frame.depth.type() == CV_32FC1,
                       "frame of camera '" << frame.camera << "' has a depth image that is not float metres");
  const bool has_depth = !frame.depth.empty();
  const int w = has_depth ? frame.depth.cols : frame.rgb.cols, h = has_depth ? frame.depth.rows : frame.rgb.rows;
  // The frame's one draw from the caller's generator keys a stream per row and pass (cv::RNG's
  // multiply-with-carry generator, its ziggurat normals): rows run in parallel, and the frame is
  // the same whatever the thread count.
  const std::uint64_t key = rng();
  const CameraIntrinsics& k = frame.intrinsics;
  const double start = o.grazing_start_deg * M_PI / 180, end = o.grazing_end_deg * M_PI / 180;
  const double cos_start = std::cos(start);
  // The smoothing averages the noise down by sum h^2 per axis; drawing it that much larger keeps
  // each pixel's sigma at sigma(z) (away from a surface's edges).
  const std::vector<double> kernel = LateralKernel(o.lateral_length_px);
  double gain = 0;
  for (double x : kernel) gain += x * x;
  const double noise_scale = 1.0 / gain;

  auto quantize = [&](double noisy) {
    if (o.baseline > 0 && noisy > 0) {
      const double step = 1.0 / o.subpixel;
      const double disparity = std::max(step, std::round(k.fx * o.baseline / noisy / step) * step);
      noisy = k.fx * o.baseline / disparity;
    }
    return noisy > 0 ? static_cast<float>(noisy) : kNan;
  };

  // Dropout decisions read the noiseless depth, so they are made on a copy. With the lateral
  // smoothing the noisy depth is kept (in double) until it is smoothed, then quantized.
  const bool smooth = has_depth && o.lateral_length_px > 0;
  const bool depth_noise = has_depth && (o.min_range > 0 || o.max_range > 0 || o.depth_sigma_const > 0 ||
                                         o.depth_sigma_quadratic > 0 || o.baseline > 0 || smooth ||
                                         (o.edge_jump > 0 && o.edge_dropout > 0) || start < M_PI / 2 || o.random_dropout > 0);
  const cv::Mat clean = depth_noise ? frame.depth.clone() : cv::Mat();
  cv::Mat noisy_depth(smooth ? frame.depth.size() : cv::Size(), CV_64FC1, cv::Scalar(NAN));
  tbb::parallel_for(0, depth_noise ? h : 0, [&](int v) {
    cv::RNG r(NoiseStreamSeed(key, 0, v));
    cv::Mat gaussian(1, w, CV_32FC1);
    r.fill(gaussian, cv::RNG::NORMAL, 0.0, 1.0);
    const float* g = gaussian.ptr<float>();
    float* z = frame.depth.ptr<float>(v);
    for (int u = 0; u < w; ++u) {
      const float z0 = clean.at<float>(v, u);
      if (!std::isfinite(z0)) continue;
      bool drop = (o.min_range > 0 && z0 < o.min_range) || (o.max_range > 0 && z0 > o.max_range);
      if (!drop && o.edge_jump > 0 && o.edge_dropout > 0 && AtEdge(clean, u, v, o.edge_jump)) {
        drop = r.uniform(0.0, 1.0) < o.edge_dropout;
      }
      if (!drop && start < M_PI / 2) {
        const double cosine = IncidenceCosine(clean, k, u, v);
        if (std::isfinite(cosine) && cosine < cos_start) {
          const double angle = std::acos(cosine);
          drop = angle >= end || r.uniform(0.0, 1.0) < (angle - start) / (end - start);
        }
      }
      if (!drop && o.random_dropout > 0) drop = r.uniform(0.0, 1.0) < o.random_dropout;
      if (drop) {
        z[u] = kNan;
        continue;
      }
      const double noisy = z0 + noise_scale * o.DepthSigma(z0) * g[u];
      if (smooth) {
        noisy_depth.at<double>(v, u) = noisy;
      } else {
        z[u] = quantize(noisy);
      }
    }
  });
  if (smooth) {
    SmoothRuns(noisy_depth, clean, o.lateral_length_px, o.edge_jump);
    cv::Mat noisy_t = noisy_depth.t(), clean_t = clean.t();
    SmoothRuns(noisy_t, clean_t, o.lateral_length_px, o.edge_jump);
    noisy_depth = noisy_t.t();
    for (int v = 0; v < h; ++v) {
      float* z = frame.depth.ptr<float>(v);
      for (int u = 0; u < w; ++u) z[u] = std::isfinite(noisy_depth.at<double>(v, u)) ? quantize(noisy_depth.at<double>(v, u)) : kNan;
    }
  }

  if (o.colour.enabled()) ApplyColourCamera(o.colour, key, state, frame, labels);
  if (o.color_sigma > 0 && !frame.rgb.empty()) {  // a depth-only frame has no colour to disturb
    tbb::parallel_for(0, h, [&](int v) {
      cv::RNG r(NoiseStreamSeed(key, 1, v));
      cv::Mat noise(1, 3 * w, CV_32FC1);
      r.fill(noise, cv::RNG::NORMAL, 0.0, o.color_sigma);
      unsigned char* px = frame.rgb.ptr<unsigned char>(v);
      const float* n = noise.ptr<float>();
      for (int i = 0; i < 3 * w; ++i) px[i] = cv::saturate_cast<unsigned char>(px[i] + n[i]);
    });
  }
}

}  // namespace

void ApplySensorNoise(const SensorNoiseOptions& o, std::mt19937_64& rng, SensorFrame& frame, ColourCameraState* state) {
  Apply(o, rng, frame, state, {});
}

void ApplySensorNoise(const SensorNoiseOptions& o, std::mt19937_64& rng, RgbdFrame& frame, ColourCameraState* state) {
  Apply(o, rng, frame, state, {&frame.geom_labels, &frame.body_labels});
}

}  // namespace seeksim::sim
