#include "scenarios/trials/noise_fit.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <opencv2/imgproc.hpp>

#include "detector/graph/scene_graph.h"
#include "sim/check.h"

namespace seeksim::scenarios {
namespace graph = detector::graph;

namespace {

constexpr int kSecondDifferenceStep = 2;  // pixels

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

// Median gap between neighbouring distinct values of `z` (m); 0 when fewer than 20 distinct values.
double QuantizationStep(std::vector<double> z) {
  std::sort(z.begin(), z.end());
  std::vector<double> gaps;
  for (size_t i = 1; i < z.size(); ++i) {
    if (z[i] - z[i - 1] > 1e-6) gaps.push_back(z[i] - z[i - 1]);
  }
  if (gaps.size() < 20) return 0;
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
  std::map<int, std::vector<double>> residuals, depths;  // by bin: depth errors along the ray; depths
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
    const int ds = o.segmentation.downsample, k = kSecondDifferenceStep;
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
    for (int r = k; r + k < depth.rows; ++r) {
      for (int c = k; c + k < depth.cols; ++c) {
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
        for (const auto& [dr, dc] : {std::pair{0, k}, std::pair{k, 0}}) {
          const float a = depth.at<float>(r - dr, c - dc), b = depth.at<float>(r + dr, c + dc);
          if (!std::isfinite(a) || !std::isfinite(b) || plane_at(r - dr, c - dc) != l || plane_at(r + dr, c + dc) != l) continue;
          const double e = (1.0 / z - 0.5 * (1.0 / a + 1.0 / b)) * z_plane * z_plane / std::sqrt(1.5);
          const int bin = static_cast<int>(std::floor(z_plane / o.bin_width));
          residuals[bin].push_back(e);
          depths[bin].push_back(z);
          z_sum[bin] += z_plane;
        }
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
  for (auto& [bin, r] : residuals) {
    if (static_cast<int>(r.size()) < o.min_bin_points) continue;
    NoiseBin b;
    b.points = static_cast<int>(r.size());
    b.z = z_sum[bin] / b.points;
    b.sigma = RobustSigma(r);
    b.model = o.base.DepthSigma(b.z);
    b.step = QuantizationStep(depths[bin]);
    b.model_step = o.base.QuantizationStep(b.z, fit.fx);
    if (b.sigma > 0) fit.bins.push_back(b);
  }
  SEEKSIM_THROW_UNLESS(!fit.bins.empty(), "fit-noise: no depth bin holds " << o.min_bin_points << " points of large planes ("
                                                                         << fit.planes << " planes found); give frames with walls, a floor or a table");
  FitSigma(fit.bins, fit.sigma_const, fit.sigma_quadratic);
  std::vector<double> subpixels;
  for (NoiseBin& b : fit.bins) {
    b.fitted = fit.sigma_const + fit.sigma_quadratic * b.z * b.z;
    fit.max_relative_error = std::max(fit.max_relative_error, std::abs(b.fitted - b.sigma) / b.sigma);
    // A step resolved well above the file's own resolution (1 mm) says what the disparity step is.
    if (b.step > 0.002 && o.base.baseline > 0) subpixels.push_back(b.z * b.z / (fit.fx * o.base.baseline * b.step));
  }
  fit.edges = static_cast<int>(jumps);
  fit.edge_gap_fraction = jumps ? static_cast<double>(gapped) / jumps : 0;
  fit.fitted = o.base;
  fit.fitted.depth_sigma_const = fit.sigma_const;
  fit.fitted.depth_sigma_quadratic = fit.sigma_quadratic;
  fit.fitted.edge_dropout = 1 - std::sqrt(std::max(0.0, 1 - fit.edge_gap_fraction));
  if (!subpixels.empty()) {
    std::nth_element(subpixels.begin(), subpixels.begin() + subpixels.size() / 2, subpixels.end());
    fit.fitted.subpixel = std::max(1.0, subpixels[subpixels.size() / 2]);
  }
  return fit;
}

}  // namespace seeksim::scenarios
