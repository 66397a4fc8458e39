#include "scenarios/trials/noise_fit.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <array>
#include <map>
#include <random>
#include <tuple>
#include <opencv2/imgproc.hpp>

#include "detector/graph/scene_graph.h"
#include "sim/check.h"

namespace seeksim::scenarios {
namespace graph = detector::graph;

namespace {

// The lags (pixels) of the second differences: with independent noise their variance is the same
// at every lag; a sensor's lateral smoothing makes it grow with the lag.
constexpr int kLags[] = {1, 2, 3, 4};
constexpr int kLagCount = sizeof kLags / sizeof kLags[0];

// The standard deviation of `v` without its outliers (a triple that straddles a plane's edge): the
// central 96% first (quantized depth has no useful median absolute deviation), then clipped at 3.5
// sigma until it settles.
double RobustSigma(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  const size_t lo = v.size() / 50, hi = v.size() - v.size() / 50;
  auto moments = [&](auto keep, double correction) {
    double n = 0, sum = 0, sq = 0;
    for (size_t i = 0; i < v.size(); ++i) {
      if (!keep(i)) continue;
      n += 1;
      sum += v[i];
      sq += v[i] * v[i];
    }
    const double mean = n > 0 ? sum / n : 0;
    return std::pair{mean, n > 1 ? std::sqrt(std::max(0.0, sq / n - mean * mean)) / correction : 0.0};
  };
  // A Gaussian's central 96% holds 0.890 of its standard deviation, its 3.5-sigma core 0.9955.
  auto [mean, sigma] = moments([&](size_t i) { return i >= lo && i < hi; }, 0.890);
  for (int round = 0; round < 5 && sigma > 0; ++round) {
    const double m = mean, s = sigma;
    std::tie(mean, sigma) = moments([&](size_t i) { return std::abs(v[i] - m) <= 3.5 * s; }, 0.9955);
  }
  return sigma;
}

// Median gap between neighbouring distinct values of `z` (m); 0 when fewer than 4 distinct values. A
// bin of unquantized depth gives a gap near the float's resolution.
double QuantizationStep(std::vector<double> z) {
  std::sort(z.begin(), z.end());
  std::vector<double> gaps;
  for (size_t i = 1; i < z.size(); ++i) {
    if (z[i] - z[i - 1] > 1e-6) gaps.push_back(z[i] - z[i - 1]);
  }
  if (gaps.size() < 3) return 0;
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  return gaps[gaps.size() / 2];
}

// Weighted least squares of sigma = c + q z^2 with c, q >= 0.
void FitSigma(const std::vector<NoiseBin>& bins, double& c, double& q) {
  auto solve = [&](bool with_c, bool with_q) {
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    for (const NoiseBin& n : bins) {
      // Relative error matters (each bin within a fraction of its sigma): weight 1/sigma^2, and bins
      // of 5000 points or more count alike (the nearest planes hold most points).
      const double w = std::min(n.points, 5000) / (n.sigma * n.sigma);
      const Eigen::Vector2d x(with_c ? 1.0 : 0.0, with_q ? n.z * n.z : 0.0);
      A += w * x * x.transpose();
      b += w * x * n.sigma;
    }
    if (!with_c) A(0, 0) = 1;
    if (!with_q) A(1, 1) = 1;
    const Eigen::Vector2d s = A.ldlt().solve(b);
    c = with_c ? s[0] : 0;
    q = with_q ? s[1] : 0;
  };
  solve(true, true);
  if (c < 0) solve(false, true);
  if (q < 0) solve(true, false);
}

using LagResiduals = std::array<std::vector<double>, kLagCount>;

// The second differences of inverse depth centred on pixel (r, c) at every lag, along its row and
// its column, whose three pixels are valid and on the same plane (`same(r, c)`), in metres of depth
// along the ray (z_plane is the plane's depth there). Returns whether any was taken.
template <typename Same>
bool AddLagResiduals(const cv::Mat& depth, int r, int c, double z_plane, Same same, LagResiduals& out) {
  const float z = depth.at<float>(r, c);
  bool any = false;
  for (int i = 0; i < kLagCount; ++i) {
    const int k = kLags[i];
    for (const auto& [dr, dc] : {std::pair{0, k}, std::pair{k, 0}}) {
      if (r - dr < 0 || c - dc < 0 || r + dr >= depth.rows || c + dc >= depth.cols) continue;
      const float a = depth.at<float>(r - dr, c - dc), b = depth.at<float>(r + dr, c + dc);
      if (!std::isfinite(a) || !std::isfinite(b) || !same(r - dr, c - dc) || !same(r + dr, c + dc)) continue;
      out[i].push_back((1.0 / z - 0.5 * (1.0 / a + 1.0 / b)) * z_plane * z_plane / std::sqrt(1.5));
      any = true;
    }
  }
  return any;
}

// The residuals' sigma at every lag that the sensor model gives on a patch of a plane like the
// bin's (its depth, its inverse depth's slope per pixel), with a per-pixel sigma `sigma` and lateral
// smoothing `length`: the fit inverts the model by running it. The same seed for every call, so the
// result changes smoothly with sigma and length.
std::array<double, kLagCount> SimulatedLagSigmas(const NoiseBin& b, const sim::SensorNoiseOptions& quantization, double fx,
                                                 double sigma, double length) {
  constexpr int kPatch = 64;
  sim::SensorFrame patch;
  patch.intrinsics.width = patch.intrinsics.height = kPatch;
  patch.intrinsics.fx = patch.intrinsics.fy = fx;
  patch.intrinsics.cx = patch.intrinsics.cy = (kPatch - 1) / 2.0;
  patch.depth.create(kPatch, kPatch, CV_32FC1);
  cv::Mat truth(kPatch, kPatch, CV_64FC1);
  for (int r = 0; r < kPatch; ++r) {
    for (int c = 0; c < kPatch; ++c) {
      const double w = 1 / b.z + b.slope_u * (c - kPatch / 2) + b.slope_v * (r - kPatch / 2);
      truth.at<double>(r, c) = 1 / w;
      patch.depth.at<float>(r, c) = static_cast<float>(1 / w);
    }
  }
  sim::SensorNoiseOptions model;
  model.depth_sigma_const = sigma;
  model.lateral_length_px = length;
  model.baseline = quantization.baseline;
  model.subpixel = quantization.subpixel;
  std::mt19937_64 rng(1);
  sim::ApplySensorNoise(model, rng, patch);
  LagResiduals residuals;
  auto same = [](int, int) { return true; };
  for (int r = 0; r < kPatch; ++r) {
    for (int c = 0; c < kPatch; ++c) {
      if (std::isfinite(patch.depth.at<float>(r, c))) AddLagResiduals(patch.depth, r, c, truth.at<double>(r, c), same, residuals);
    }
  }
  std::array<double, kLagCount> sigmas{};
  for (int i = 0; i < kLagCount; ++i) sigmas[i] = RobustSigma(residuals[i]);
  return sigmas;
}

// For a lateral smoothing `length`, the bin's per-pixel sigma whose simulated residuals match the
// measured ones on average over the lags (bisection in log sigma); returns the mean squared log misfit.
double FitBinSigma(const NoiseBin& b, const sim::SensorNoiseOptions& quantization, double fx, double length, double& sigma) {
  auto mean_log = [](const std::array<double, kLagCount>& s) {
    double m = 0;
    for (double x : s) m += std::log(std::max(x, 1e-9)) / kLagCount;
    return m;
  };
  const double target = mean_log(b.lag_sigma);
  double lo = std::log(b.lag_sigma[0] * 0.05), hi = std::log(b.lag_sigma[kLagCount - 1] * 4);
  for (int round = 0; round < 12; ++round) {
    const double mid = 0.5 * (lo + hi);
    (mean_log(SimulatedLagSigmas(b, quantization, fx, std::exp(mid), length)) < target ? lo : hi) = mid;
  }
  sigma = std::exp(0.5 * (lo + hi));
  const std::array<double, kLagCount> s = SimulatedLagSigmas(b, quantization, fx, sigma, length);
  double err = 0;
  for (int i = 0; i < kLagCount; ++i) err += std::pow(std::log(s[i] / b.lag_sigma[i]), 2) / kLagCount;
  return err;
}

// The lateral smoothing's length L (0 to 6 px, in steps of 0.5 and then of 0.125 about the best) that
// best explains how the residuals grow with the lag in every bin, then each bin's per-pixel sigma.
void FitLateralSmoothing(NoiseFit& fit, const sim::SensorNoiseOptions& quantization) {
  double best = INFINITY;
  std::vector<double> sigmas(fit.bins.size()), best_sigmas;
  auto consider = [&](double length) {
    double err = 0, weight = 0;
    for (size_t i = 0; i < fit.bins.size(); ++i) {
      const double w = std::min(fit.bins[i].points, 5000);
      err += w * FitBinSigma(fit.bins[i], quantization, fit.fx, length, sigmas[i]);
      weight += w;
    }
    if (err / weight < best) best = err / weight, fit.lateral_length_px = length, best_sigmas = sigmas;
  };
  for (int step = 0; step <= 12; ++step) consider(0.5 * step);
  const double coarse = fit.lateral_length_px;
  for (int step = -3; step <= 3; ++step) {
    if (step != 0 && coarse + 0.125 * step >= 0) consider(coarse + 0.125 * step);
  }
  for (size_t i = 0; i < fit.bins.size(); ++i) fit.bins[i].sigma = best_sigmas[i];
}

// The residuals the fitted model (sigma(z), L, quantization) gives in each bin, and the worst relative
// difference from the measured ones.
void CheckResiduals(NoiseFit& fit, const sim::SensorNoiseOptions& quantization) {
  fit.residual_error = 0;
  for (NoiseBin& b : fit.bins) {
    b.model_lag_sigma = SimulatedLagSigmas(b, quantization, fit.fx, b.fitted, fit.lateral_length_px);
    for (int i = 0; i < kLagCount; ++i) {
      const double error = std::abs(b.model_lag_sigma[i] - b.lag_sigma[i]) / b.lag_sigma[i];
      fit.residual_error_by_lag[i] = std::max(fit.residual_error_by_lag[i], error);
      fit.residual_error = std::max(fit.residual_error, error);
    }
  }
}

}  // namespace

void NoiseFitOptions::Validate() const {
  SEEKSIM_THROW_UNLESS(bin_width > 0 && std::isfinite(bin_width), "fit-noise: bin width " << ExactNumber(bin_width) << " must be > 0");
  SEEKSIM_THROW_UNLESS(min_bin_points >= 10 && min_plane_points >= 10, "fit-noise: point minimums must be >= 10");
  base.Validate();
  segmentation.Validate();
}

NoiseFit FitSensorNoise(const std::vector<sim::SensorFrame>& frames, const NoiseFitOptions& o) {
  o.Validate();
  SEEKSIM_THROW_UNLESS(!frames.empty(), "fit-noise: no frames");
  NoiseFit fit;
  std::map<int, LagResiduals> residuals;  // by bin and lag: depth errors along the ray
  std::map<int, std::vector<double>> depths;              // by bin
  std::map<int, std::array<double, 2>> slope_sum;         // by bin: |d(1/z)/du|, |d(1/z)/dv|
  std::map<int, double> z_sum;
  long jumps = 0, gapped = 0;
  for (const sim::SensorFrame& raw : frames) {
    sim::SensorFrame frame = raw;
    frame.X_BC = Eigen::Isometry3d::Identity();
    fit.fx += frame.intrinsics.fx / frames.size();
    const graph::SceneGraph g = graph::SceneGraph::Build(frame, o.segmentation);
    std::vector<bool> large(g.size(), false);
    for (const graph::SurfaceNode& n : g.nodes()) {
      large[n.id] = static_cast<int>(n.points_B.size()) >= o.min_plane_points && n.extent2 >= o.min_plane_extent;
      fit.planes += large[n.id] ? 1 : 0;
    }
    // On a plane, inverse depth is affine in the pixel coordinates, so w(x) - (w(x-k) + w(x+k)) / 2 is
    // noise alone (no fit, no bending of a large plane, no segmentation error): with independent
    // noise its variance is 1.5 sigma_w^2, and sigma_z = sigma_w z^2. Taken along rows and columns of
    // the raw depth, where all three pixels lie on one large plane.
    const cv::Mat& depth = raw.depth;
    // Each large plane's pixels with its holes closed: the segmentation leaves out the pixels that
    // stray furthest from the plane, and the noise measured on what it kept alone would be too small.
    const int ds = g.grid_step();
    cv::Mat plane(g.labels().size(), CV_32SC1, cv::Scalar(-1));
    for (const graph::SurfaceNode& n : g.nodes()) {
      if (!large[n.id]) continue;
      cv::Mat mask = g.labels() == n.id;
      cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(7, 7)));
      cv::erode(mask, mask, cv::Mat());  // and off its edges, where a triple would reach past it
      plane.setTo(n.id, mask & (plane < 0));
    }
    auto plane_at = [&](int r, int c) { return plane.at<int>(std::min(r / ds, plane.rows - 1), std::min(c / ds, plane.cols - 1)); };
    const sim::CameraIntrinsics& K = raw.intrinsics;
    for (int r = 0; r < depth.rows; ++r) {
      for (int c = 0; c < depth.cols; ++c) {
        const int l = plane_at(r, c);
        if (l < 0) continue;
        const float z = depth.at<float>(r, c);
        if (!std::isfinite(z)) continue;
        // The plane's depth at this pixel bins it: binning by the measured depth would split a plane
        // at a bin's edge by the sign of its noise.
        const graph::SurfaceNode& n = g.nodes()[l];
        const Eigen::Vector3d ray((c - K.cx) / K.fx, (r - K.cy) / K.fy, 1.0);
        const double z_plane = n.normal_B.dot(n.centroid_B) / n.normal_B.dot(ray);
        if (!(z_plane > 0) || std::abs(z - z_plane) > 0.1 * z_plane) continue;  // an occluder, not the plane
        const int bin = static_cast<int>(std::floor(z_plane / o.bin_width));
        if (!AddLagResiduals(depth, r, c, z_plane, [&](int rr, int cc) { return plane_at(rr, cc) == l; }, residuals[bin])) continue;
        depths[bin].push_back(z);
        z_sum[bin] += z_plane;
        // The inverse depth's slope per pixel on this plane, w = n . ray / (n . centroid).
        const double d = n.normal_B.dot(n.centroid_B);
        slope_sum[bin][0] += std::abs(n.normal_B.x() / (K.fx * d));
        slope_sum[bin][1] += std::abs(n.normal_B.y() / (K.fy * d));
      }
    }
    // Edge dropout along rows of the full-resolution depth.
    for (int r = 0; r < depth.rows; ++r) {
      const float* d = depth.ptr<float>(r);
      int last = -1;
      for (int c = 0; c < depth.cols; ++c) {
        if (!std::isfinite(d[c])) continue;
        if (last >= 0 && c - last - 1 <= 6) {
          const double a = d[last], b = d[c];
          if (std::abs(a - b) / std::min(a, b) > o.base.edge_jump) {
            ++jumps;
            gapped += c - last > 1 ? 1 : 0;
          }
        }
        last = c;
      }
    }
  }
  for (auto& [bin, lags] : residuals) {
    NoiseBin b;
    b.points = static_cast<int>(depths[bin].size());
    if (b.points < o.min_bin_points || static_cast<int>(lags[kLagCount - 1].size()) < o.min_bin_points / 4) continue;
    b.z = z_sum[bin] / b.points;
    b.slope_u = slope_sum[bin][0] / b.points;
    b.slope_v = slope_sum[bin][1] / b.points;
    for (int i = 0; i < kLagCount; ++i) b.lag_sigma[i] = RobustSigma(lags[i]);
    b.model = o.base.DepthSigma(b.z);
    b.step = QuantizationStep(depths[bin]);
    b.model_step = o.base.QuantizationStep(b.z, fit.fx);
    if (b.lag_sigma[1] > 0) fit.bins.push_back(b);
  }
  SEEKSIM_THROW_UNLESS(!fit.bins.empty(), "fit-noise: no depth bin holds " << o.min_bin_points << " points of large planes ("
                                                                         << fit.planes << " planes found); give frames with walls, a floor or a table");
  std::vector<double> subpixels;
  for (const NoiseBin& b : fit.bins) {
    // A step resolved well above the file's own resolution (1 mm) says what the disparity step is.
    if (b.step > 0.002 && o.base.baseline > 0) subpixels.push_back(b.z * b.z / (fit.fx * o.base.baseline * b.step));
  }
  fit.fitted = o.base;
  if (!subpixels.empty()) {
    std::nth_element(subpixels.begin(), subpixels.begin() + subpixels.size() / 2, subpixels.end());
    fit.fitted.subpixel = std::max(1.0, subpixels[subpixels.size() / 2]);
  }
  // The frames are quantized when the median bin resolves a step of at least a fifth of the base
  // model's (unquantized depth gives gaps near the float's resolution, thousands of times smaller).
  sim::SensorNoiseOptions quantization;
  std::vector<double> step_ratios;
  for (const NoiseBin& b : fit.bins) step_ratios.push_back(b.model_step > 0 ? b.step / b.model_step : 0);
  std::nth_element(step_ratios.begin(), step_ratios.begin() + step_ratios.size() / 2, step_ratios.end());
  if (step_ratios[step_ratios.size() / 2] >= 0.2) quantization.baseline = o.base.baseline, quantization.subpixel = fit.fitted.subpixel;
  FitLateralSmoothing(fit, quantization);
  FitSigma(fit.bins, fit.sigma_const, fit.sigma_quadratic);
  for (NoiseBin& b : fit.bins) {
    b.fitted = fit.sigma_const + fit.sigma_quadratic * b.z * b.z;
    fit.max_relative_error = std::max(fit.max_relative_error, std::abs(b.fitted - b.sigma) / b.sigma);
  }
  CheckResiduals(fit, quantization);
  fit.edges = static_cast<int>(jumps);
  fit.edge_gap_fraction = jumps ? static_cast<double>(gapped) / jumps : 0;
  fit.fitted.depth_sigma_const = fit.sigma_const;
  fit.fitted.lateral_length_px = fit.lateral_length_px;
  fit.fitted.depth_sigma_quadratic = fit.sigma_quadratic;
  fit.fitted.edge_dropout = 1 - std::sqrt(std::max(0.0, 1 - fit.edge_gap_fraction));
  return fit;
}

}  // namespace seeksim::scenarios
