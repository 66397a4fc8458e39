#include "sim/colour_camera.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include "sim/check.h"
#include "sim/lens_distortion.h"

namespace seeksim::sim {

std::uint64_t NoiseStreamSeed(std::uint64_t key, std::uint64_t pass, int row) {
  std::uint64_t x = key ^ (pass * 0xd1b54a32d192ed03ULL) ^ (static_cast<std::uint64_t>(row) * 0x9e3779b97f4a7c15ULL);
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x != 0 ? x : 1;  // cv::RNG(0) is a fixed state of its own
}

const options::Schema<ColourCameraOptions>& ColourCameraSchema() {
  using O = ColourCameraOptions;
  using options::Info;
  static const options::Schema<O> schema({
      options::NumberField<O>(Info("read_noise_r", "", "red read noise sigma, 8-bit units at gain 1").In({0, 50}), &O::read_noise_r),
      options::NumberField<O>(Info("read_noise_g", "", "green read noise sigma, 8-bit units at gain 1").In({0, 50}), &O::read_noise_g),
      options::NumberField<O>(Info("read_noise_b", "", "blue read noise sigma, 8-bit units at gain 1").In({0, 50}), &O::read_noise_b),
      options::NumberField<O>(Info("shot_noise_r", "", "red shot noise: variance per 8-bit unit of signal at gain 1").In({0, 20}),
                              &O::shot_noise_r),
      options::NumberField<O>(Info("shot_noise_g", "", "green shot noise: variance per 8-bit unit of signal at gain 1").In({0, 20}),
                              &O::shot_noise_g),
      options::NumberField<O>(Info("shot_noise_b", "", "blue shot noise: variance per 8-bit unit of signal at gain 1").In({0, 20}),
                              &O::shot_noise_b),
      options::NumberField<O>(Info("blur_sigma_px", "", "optical blur: the Gaussian PSF's sigma in pixels").In({0, 20}), &O::blur_sigma_px),
      options::NumberField<O>(Info("defocus_focus_m", "", "focus distance of the defocus blur (frames with depth); 0 = none").In({0, 100}),
                              &O::defocus_focus_m),
      options::NumberField<O>(Info("defocus_px_per_diopter", "", "PSF sigma in pixels per dioptre |1/z - 1/focus|").In({0, 50}),
                              &O::defocus_px_per_diopter),
      options::NumberField<O>(Info("k1", "", "radial distortion r^2 (OpenCV)").In({-1, 1}), &O::k1),
      options::NumberField<O>(Info("k2", "", "radial distortion r^4 (OpenCV)").In({-1, 1}), &O::k2),
      options::NumberField<O>(Info("p1", "", "tangential distortion (OpenCV)").In({-0.1, 0.1}), &O::p1),
      options::NumberField<O>(Info("p2", "", "tangential distortion (OpenCV)").In({-0.1, 0.1}), &O::p2),
      options::NumberField<O>(Info("k3", "", "radial distortion r^6 (OpenCV)").In({-1, 1}), &O::k3),
      options::NumberField<O>(Info("vignetting", "", "fraction of the light lost at the image's corners").In({0, 0.95}), &O::vignetting),
      options::BooleanField<O>(Info("auto_white_balance", "", "grey-world white balance per frame"), &O::auto_white_balance),
      options::NumberField<O>(Info("white_balance_sigma", "", "sigma of ln(gain) of red and of blue, drawn per frame").In({0, 1}),
                              &O::white_balance_sigma),
      options::BooleanField<O>(Info("auto_exposure", "", "the gain follows the scene's brightness"), &O::auto_exposure),
      options::NumberField<O>(Info("exposure_target", "", "mean luminance auto-exposure aims at, 8-bit units").In({1, 254}),
                              &O::exposure_target),
      options::NumberField<O>(Info("exposure_lag_s", "", "auto-exposure's time constant, s").In({0, 60}), &O::exposure_lag_s),
      options::NumberField<O>(Info("exposure_min", "", "lowest gain auto-exposure sets").In({0.01, 1}), &O::exposure_min),
      options::NumberField<O>(Info("exposure_max", "", "highest gain auto-exposure sets").In({1, 1000}), &O::exposure_max),
      options::IntegerField<O>(Info("jpeg_quality", "", "JPEG compression quality; 0 = none").In({0, 100}), &O::jpeg_quality),
      options::NumberField<O>(Info("exposure_time_s", "", "exposure time of the motion blur; 0 = none").In({0, 1}), &O::exposure_time_s),
      options::NumberField<O>(Info("motion_blur_depth_m", "", "depth of the motion blur's flow in frames without depth, m")
                                  .In({0.01, 1000}), &O::motion_blur_depth_m),
  });
  return schema;
}

bool ColourCameraOptions::enabled() const {
  return noisy() || blur_sigma_px > 0 || (defocus_focus_m > 0 && defocus_px_per_diopter > 0) || distortion().any() ||
         vignetting > 0 || auto_white_balance || white_balance_sigma > 0 || auto_exposure || jpeg_quality > 0 || exposure_time_s > 0;
}

double ColourCameraOptions::NoiseSigma(int c, double signal, double gain) const {
  const double read[] = {read_noise_r, read_noise_g, read_noise_b}, shot[] = {shot_noise_r, shot_noise_g, shot_noise_b};
  return std::sqrt(gain * gain * read[c] * read[c] + gain * shot[c] * std::max(0.0, signal));
}

void ColourCameraOptions::Validate(const std::string& where) const {
  ColourCameraSchema().Validate(*this, where);
  SEEKSIM_THROW_UNLESS(exposure_min < exposure_max, where << ".exposure_min = " << exposure_min << " must be below exposure_max = "
                                                          << exposure_max);
}

namespace {

// The image averaged along each pixel's optical flow over the exposure; returns the largest flow (px).
double MotionBlur(const ColourCameraOptions& o, SensorFrame& frame) {
  const CameraIntrinsics& k = frame.intrinsics;
  const Eigen::Vector3d w = frame.V_C.head<3>(), vel = frame.V_C.tail<3>();
  const int width = frame.rgb.cols, height = frame.rgb.rows;
  const bool has_depth = !frame.depth.empty();
  // The image motion over the exposure of a static point at pixel (u, v), seen from a camera moving with (w, vel).
  auto flow = [&](int u, int v) {
    const float* z = has_depth ? frame.depth.ptr<float>(v) : nullptr;
    const double x = (u - k.cx) / k.fx, y = (v - k.cy) / k.fy;
    const double depth = z && std::isfinite(z[u]) && z[u] > 0 ? z[u] : o.motion_blur_depth_m;
    const double xdot = (-vel.x() + x * vel.z()) / depth + x * y * w.x() - (1 + x * x) * w.y() + y * w.z();
    const double ydot = (-vel.y() + y * vel.z()) / depth + (1 + y * y) * w.x() - x * y * w.y() - x * w.z();
    return Eigen::Vector2d(k.fx * xdot * o.exposure_time_s, k.fy * ydot * o.exposure_time_s);
  };
  // A camera at rest (a settled arm) costs one look at a coarse grid.
  double coarse = 0;
  for (int v = 0; v < height; v += 8) {
    for (int u = 0; u < width; u += 8) coarse = std::max(coarse, flow(u, v).norm());
  }
  if (coarse < 0.1) return coarse;
  cv::Mat du(height, width, CV_32FC1), dv(height, width, CV_32FC1);
  double largest = 0;
  for (int v = 0; v < height; ++v) {
    float* pu = du.ptr<float>(v);
    float* pv = dv.ptr<float>(v);
    for (int u = 0; u < width; ++u) {
      const Eigen::Vector2d d = flow(u, v);
      pu[u] = static_cast<float>(d.x());
      pv[u] = static_cast<float>(d.y());
      largest = std::max(largest, d.norm());
    }
  }
  if (largest < 0.25) return largest;
  const int samples = std::min(32, static_cast<int>(std::ceil(largest)) + 1);
  cv::Mat sum(height, width, CV_32FC3, cv::Scalar::all(0)), mx(height, width, CV_32FC1), my(height, width, CV_32FC1), shifted;
  for (int s = 0; s < samples; ++s) {
    const float t = static_cast<float>(s) / (samples - 1) - 0.5f;
    for (int v = 0; v < height; ++v) {
      float* x = mx.ptr<float>(v);
      float* y = my.ptr<float>(v);
      const float* pu = du.ptr<float>(v);
      const float* pv = dv.ptr<float>(v);
      for (int u = 0; u < width; ++u) x[u] = u + t * pu[u], y[u] = v + t * pv[u];
    }
    cv::remap(frame.rgb, shifted, mx, my, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::accumulate(shifted, sum);
  }
  sum.convertTo(frame.rgb, CV_8UC3, 1.0 / samples);
  return largest;
}

// The PSF: a Gaussian, widened by defocus where the frame has depth.
void OpticalBlur(const ColourCameraOptions& o, SensorFrame& frame) {
  const bool defocus = o.defocus_focus_m > 0 && o.defocus_px_per_diopter > 0 && !frame.depth.empty();
  if (!defocus) {
    if (o.blur_sigma_px > 0) cv::GaussianBlur(frame.rgb, frame.rgb, cv::Size(), o.blur_sigma_px, o.blur_sigma_px, cv::BORDER_REFLECT);
    return;
  }
  // Each pixel's sigma, and the image blurred at a ladder of sigmas it interpolates between.
  constexpr double kLevels[] = {0, 0.5, 1, 1.5, 2, 3, 4, 6, 8};
  constexpr int kCount = sizeof kLevels / sizeof kLevels[0];
  cv::Mat sigma(frame.rgb.size(), CV_32FC1);
  double largest = 0;
  for (int v = 0; v < sigma.rows; ++v) {
    const float* z = frame.depth.ptr<float>(v);
    float* s = sigma.ptr<float>(v);
    for (int u = 0; u < sigma.cols; ++u) {
      const double dioptres = std::isfinite(z[u]) && z[u] > 0 ? std::abs(1.0 / z[u] - 1.0 / o.defocus_focus_m) : 0;
      s[u] = static_cast<float>(std::min(kLevels[kCount - 1], std::hypot(o.blur_sigma_px, o.defocus_px_per_diopter * dioptres)));
      largest = std::max<double>(largest, s[u]);
    }
  }
  int top = 1;
  while (top < kCount - 1 && kLevels[top] < largest) ++top;
  std::vector<cv::Mat> levels(top + 1);
  levels[0] = frame.rgb;
  for (int i = 1; i <= top; ++i) cv::GaussianBlur(frame.rgb, levels[i], cv::Size(), kLevels[i], kLevels[i], cv::BORDER_REFLECT);
  cv::Mat out(frame.rgb.size(), CV_8UC3);
  tbb::parallel_for(0, out.rows, [&](int v) {
    const float* s = sigma.ptr<float>(v);
    unsigned char* px = out.ptr<unsigned char>(v);
    for (int u = 0; u < out.cols; ++u) {
      int i = 0;
      while (i + 1 < top && kLevels[i + 1] < s[u]) ++i;
      const double t = std::clamp((s[u] - kLevels[i]) / (kLevels[i + 1] - kLevels[i]), 0.0, 1.0);
      const unsigned char* a = levels[i].ptr<unsigned char>(v) + 3 * u;
      const unsigned char* b = levels[i + 1].ptr<unsigned char>(v) + 3 * u;
      for (int c = 0; c < 3; ++c) px[3 * u + c] = cv::saturate_cast<unsigned char>((1 - t) * a[c] + t * b[c]);
    }
  });
  frame.rgb = out;
}

}  // namespace

ColourCameraApplied ApplyColourCamera(const ColourCameraOptions& o, std::uint64_t key, ColourCameraState* state, SensorFrame& frame,
                                      const std::vector<cv::Mat*>& labels) {
  o.Validate();
  ColourCameraApplied applied;
  if (frame.rgb.empty() || !o.enabled()) return applied;
  SEEKSIM_THROW_UNLESS(frame.rgb.type() == CV_8UC3, "frame of camera '" << frame.camera << "' has a colour image that is not 8-bit RGB");
  const int width = frame.rgb.cols, height = frame.rgb.rows;

  // The light, as the lens forms it.
  if (o.exposure_time_s > 0) applied.motion_blur_px = MotionBlur(o, frame);
  if (o.distortion().any()) ApplyLensDistortion(o.distortion(), frame, labels);
  OpticalBlur(o, frame);

  // The frame's light, every other pixel of every other row: each channel's mean (grey-world white
  // balance) and its mean under the vignetting (auto-exposure), summed by row and then in row order,
  // so that the gains are the same whatever the thread count.
  const CameraIntrinsics& k = frame.intrinsics;
  const double corner2 = std::max({k.cx * k.cx + k.cy * k.cy, (width - 1 - k.cx) * (width - 1 - k.cx) + k.cy * k.cy,
                                   k.cx * k.cx + (height - 1 - k.cy) * (height - 1 - k.cy),
                                   (width - 1 - k.cx) * (width - 1 - k.cx) + (height - 1 - k.cy) * (height - 1 - k.cy), 1.0});
  std::vector<double> column_r2(width);  // (u - cx)^2 / r_corner^2
  for (int u = 0; u < width; ++u) column_r2[u] = (u - k.cx) * (u - k.cx) / corner2;
  // Vignetting: the light at (u, v) is 1 - vignetting r^2 / r_corner^2.
  auto light = [&](int u, int v) { return 1 - o.vignetting * ((v - k.cy) * (v - k.cy) / corner2 + column_r2[u]); };
  std::array<double, 3> mean{}, lit{};  // per channel: the mean, and the mean times the light
  long sampled = 0;
  if (o.auto_white_balance || o.auto_exposure) {
    const int rows = (height + 1) / 2;
    std::vector<std::array<double, 6>> by_row(rows);
    tbb::parallel_for(0, rows, [&](int r) {
      const int v = 2 * r;
      const unsigned char* px = frame.rgb.ptr<unsigned char>(v);
      std::array<double, 6>& sum = by_row[r];
      sum.fill(0);
      for (int u = 0; u < width; u += 2) {
        const double l = light(u, v);
        for (int c = 0; c < 3; ++c) sum[c] += px[3 * u + c], sum[3 + c] += l * px[3 * u + c];
      }
    });
    for (const auto& sum : by_row) {
      for (int c = 0; c < 3; ++c) mean[c] += sum[c], lit[c] += sum[3 + c];
    }
    sampled = static_cast<long>(rows) * ((width + 1) / 2);
  }
  if (o.auto_white_balance && mean[0] > 0 && mean[2] > 0) {
    applied.white_balance[0] = std::clamp(mean[1] / mean[0], 0.5, 2.0);
    applied.white_balance[2] = std::clamp(mean[1] / mean[2], 0.5, 2.0);
  }
  std::mt19937_64 frame_rng(NoiseStreamSeed(key, 2, -1));
  if (o.white_balance_sigma > 0) {
    std::normal_distribution<double> n(0.0, o.white_balance_sigma);
    applied.white_balance[0] *= std::exp(n(frame_rng));
    applied.white_balance[2] *= std::exp(n(frame_rng));
  }

  // The exposure's gain, from the mean luminance of the light reaching the sensor.
  if (o.auto_exposure) {
    const double luminance = (0.299 * applied.white_balance[0] * lit[0] + 0.587 * lit[1] + 0.114 * applied.white_balance[2] * lit[2]) /
                             std::max<long>(1, sampled);
    const double settled = std::clamp(o.exposure_target / std::max(luminance, 1e-3), o.exposure_min, o.exposure_max);
    applied.gain = settled;
    if (state && state->gain > 0 && std::isfinite(state->time) && frame.time >= state->time) {
      const double a = o.exposure_lag_s > 0 ? 1 - std::exp(-(frame.time - state->time) / o.exposure_lag_s) : 1.0;
      applied.gain = std::exp(std::log(state->gain) + a * (std::log(settled) - std::log(state->gain)));
    }
    if (state) *state = {applied.gain, frame.time};
  }

  // The sensor: vignetting, white balance and gain, full well, noise, 8 bits; the noise's sigma of
  // each channel by exposed level (for this gain) from a table.
  std::vector<float> sigma(3 * 256, 0.f);
  for (int c = 0; c < 3; ++c) {
    for (int i = 0; i < 256; ++i) sigma[256 * c + i] = static_cast<float>(o.NoiseSigma(c, i, applied.gain));
  }
  const float channel_gain[3] = {static_cast<float>(applied.gain * applied.white_balance[0]), static_cast<float>(applied.gain),
                                 static_cast<float>(applied.gain * applied.white_balance[2])};
  const bool noisy = o.noisy();
  // Row v exposed into `out` (RGB, or BGR for the JPEG coder).
  auto expose = [&](int v, unsigned char* out, bool bgr) {
    const float row_r2 = static_cast<float>((v - k.cy) * (v - k.cy) / corner2), vignetting = static_cast<float>(o.vignetting);
    // Unit-variance noise as the sum of four uniforms (Irwin-Hall: a Gaussian's shape to within its
    // tails beyond 3.5 sigma) from one xorshift64* draw a sample: each channel of the row its own
    // stream, so that the three chains of draws run side by side.
    std::uint64_t state[3] = {NoiseStreamSeed(key, 3, v), NoiseStreamSeed(key, 4, v), NoiseStreamSeed(key, 5, v)};
    auto unit_noise = [](std::uint64_t& s) {
      s ^= s >> 12, s ^= s << 25, s ^= s >> 27;
      const std::uint64_t x = s * 0x2545f4914f6cdd1dULL;
      const int sum = static_cast<int>(x & 0xffff) + static_cast<int>((x >> 16) & 0xffff) + static_cast<int>((x >> 32) & 0xffff) +
                      static_cast<int>(x >> 48);
      return static_cast<float>(sum - 2 * 65535.5f) * static_cast<float>(1.7320508075688772 / 65536.0);
    };
    const unsigned char* px = frame.rgb.ptr<unsigned char>(v);
    const float* table = sigma.data();
    const int to[3] = {bgr ? 2 : 0, 1, bgr ? 0 : 2};
    for (int u = 0; u < width; ++u) {
      const float l = 1.f - vignetting * (row_r2 + static_cast<float>(column_r2[u]));
      for (int c = 0; c < 3; ++c) {
        const float exposed = std::min(255.f, channel_gain[c] * l * px[3 * u + c]);
        const float noise = noisy ? table[256 * c + static_cast<int>(exposed + 0.5f)] * unit_noise(state[c]) : 0.f;
        out[3 * u + to[c]] = cv::saturate_cast<unsigned char>(exposed + noise);
      }
    }
  };
  if (o.jpeg_quality <= 0) {
    tbb::parallel_for(0, height, [&](int v) { expose(v, frame.rgb.ptr<unsigned char>(v), false); });
    return applied;
  }
  // The camera's compression, in strips of whole 16-row MCUs, each exposed and coded on its own thread:
  // JPEG's loss is per MCU, so only the decoder's chroma upsampling across a strip's edge differs from
  // coding the frame whole.
  constexpr int kStrip = 80;
  const int strips = (height + kStrip - 1) / kStrip;
  std::vector<int> failed(strips, 0);
  tbb::parallel_for(0, strips, [&](int s) {
    const cv::Rect rows(0, s * kStrip, width, std::min(kStrip, height - s * kStrip));
    cv::Mat bgr(rows.size(), CV_8UC3);
    for (int v = rows.y; v < rows.y + rows.height; ++v) expose(v, bgr.ptr<unsigned char>(v - rows.y), true);
    std::vector<unsigned char> bytes;
    if (!cv::imencode(".jpg", bgr, bytes, {cv::IMWRITE_JPEG_QUALITY, o.jpeg_quality})) {
      failed[s] = 1;
      return;
    }
    const cv::Mat decoded = cv::imdecode(bytes, cv::IMREAD_COLOR);
    if (decoded.size() != bgr.size()) {
      failed[s] = 1;
      return;
    }
    cv::Mat out = frame.rgb(rows);
    cv::cvtColor(decoded, out, cv::COLOR_BGR2RGB);
  });
  SEEKSIM_THROW_UNLESS(std::find(failed.begin(), failed.end(), 1) == failed.end(),
                       "frame of camera '" << frame.camera << "': JPEG coding failed");
  return applied;
}

}  // namespace seeksim::sim
