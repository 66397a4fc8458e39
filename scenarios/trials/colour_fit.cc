#include "scenarios/trials/colour_fit.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"

namespace seeksim::scenarios {
namespace {

constexpr int kBlock = 16;  // the NLF's blocks
constexpr int kJpegBlock = 8;

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(i), v.end());
  return v[i];
}

// Each unclipped block's (channel, mean, residual sigma).
struct BlockNoise {
  int channel;
  double mean, sigma;
};

// Each 16x16 block's noise by the finest diagonal wavelet band: HH = (a - b - c + d) / 2 over its
// 2x2 cells has white noise's sigma, and smooth shading and straight edges put little into it;
// the block's sigma is the RMS of its 64 coefficients (a median would be quantized by the 8 bits).
void CollectBlocks(const cv::Mat& rgb, std::vector<BlockNoise>& out) {
  std::vector<cv::Mat> channels;
  cv::split(rgb, channels);
  std::vector<double> hh;
  for (int c = 0; c < 3; ++c) {
    const cv::Mat& ch = channels[c];
    for (int by = 0; by + kBlock <= ch.rows; by += kBlock) {
      for (int bx = 0; bx + kBlock <= ch.cols; bx += kBlock) {
        const cv::Mat block = ch(cv::Rect(bx, by, kBlock, kBlock));
        double lo = 0, hi = 0;
        cv::minMaxLoc(block, &lo, &hi);
        if (lo <= 2 || hi >= 253) continue;  // clipped: its noise is cut
        hh.clear();
        for (int y = 0; y < kBlock; y += 2) {
          const unsigned char* r0 = block.ptr<unsigned char>(y);
          const unsigned char* r1 = block.ptr<unsigned char>(y + 1);
          for (int x = 0; x < kBlock; x += 2) hh.push_back((r0[x] - r0[x + 1] - r1[x] + r1[x + 1]) / 2.0);
        }
        double sq = 0;
        for (double h : hh) sq += h * h;
        out.push_back({c, cv::mean(block)[0], std::sqrt(sq / hh.size())});
      }
    }
  }
}

std::vector<NlfBin> BinBlocks(const std::vector<BlockNoise>& blocks, const ColourFitOptions& o) {
  std::map<std::pair<int, int>, std::vector<const BlockNoise*>> bins;
  for (const BlockNoise& b : blocks) bins[{b.channel, static_cast<int>(b.mean) / o.bin_width}].push_back(&b);
  std::vector<NlfBin> out;
  for (const auto& [key, members] : bins) {
    if (static_cast<int>(members.size()) < o.min_blocks) continue;
    NlfBin bin;
    bin.channel = key.first;
    bin.blocks = static_cast<int>(members.size());
    std::vector<double> sigmas;
    double sum = 0;
    for (const BlockNoise* b : members) sigmas.push_back(b->sigma), sum += b->mean;
    bin.intensity = sum / members.size();
    bin.sigma = Percentile(sigmas, o.block_percentile);
    out.push_back(bin);
  }
  return out;
}

cv::Mat Luminance(const cv::Mat& rgb) {
  cv::Mat grey, f;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  grey.convertTo(f, CV_32FC1);
  return f;
}

float Bilinear(const cv::Mat& f, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double ax = x - x0, ay = y - y0;
  auto at = [&](int u, int v) { return f.at<float>(std::clamp(v, 0, f.rows - 1), std::clamp(u, 0, f.cols - 1)); };
  return static_cast<float>((1 - ay) * ((1 - ax) * at(x0, y0) + ax * at(x0 + 1, y0)) + ay * ((1 - ax) * at(x0, y0 + 1) + ax * at(x0 + 1, y0 + 1)));
}

// The 10-90% rises across the strong straight edges of a frame.
void CollectEdges(const cv::Mat& rgb, const ColourFitOptions& o, std::vector<double>& widths) {
  const cv::Mat grey = Luminance(rgb);
  cv::Mat gx, gy;
  cv::Sobel(grey, gx, CV_32F, 1, 0, 3);
  cv::Sobel(grey, gy, CV_32F, 0, 1, 3);
  constexpr int kReach = 7;
  for (int v = kReach + 2; v < grey.rows - kReach - 2; ++v) {
    for (int u = kReach + 2; u < grey.cols - kReach - 2; ++u) {
      const double ex = gx.at<float>(v, u), ey = gy.at<float>(v, u), g = std::hypot(ex, ey);
      if (g < 8 * o.min_edge_contrast / 4) continue;  // Sobel's gain is 8 per unit slope; a rise over ~4 px
      const double nx = ex / g, ny = ey / g;
      // A maximum along the gradient, and the gradient the same 2 px along the edge both ways.
      auto mag = [&](double x, double y) { return std::hypot(Bilinear(gx, x, y), Bilinear(gy, x, y)); };
      if (mag(u + nx, v + ny) > g || mag(u - nx, v - ny) > g) continue;
      bool straight = true;
      for (int s : {-2, 2}) {
        const double tx = u - ny * s, ty = v + nx * s;
        const double ax = Bilinear(gx, tx, ty), ay = Bilinear(gy, tx, ty), a = std::hypot(ax, ay);
        if (a < 0.7 * g || (ax * nx + ay * ny) / a < std::cos(10 * M_PI / 180)) straight = false;
      }
      if (!straight) continue;
      // The profile across the edge, dark side first.
      constexpr int kSteps = 4 * kReach;  // quarter pixels
      std::vector<double> p(2 * kSteps + 1);
      for (int i = -kSteps; i <= kSteps; ++i) p[i + kSteps] = Bilinear(grey, u + nx * i / 4.0, v + ny * i / 4.0);
      auto side = [&](int from, int to, double* sd) {
        double s = 0, q = 0;
        for (int i = from; i <= to; ++i) s += p[i], q += p[i] * p[i];
        const int n = to - from + 1;
        *sd = std::sqrt(std::max(0.0, q / n - (s / n) * (s / n)));
        return s / n;
      };
      double sd_lo = 0, sd_hi = 0;
      const double lo = side(0, 12, &sd_lo), hi = side(2 * kSteps - 12, 2 * kSteps, &sd_hi);
      const double contrast = hi - lo;
      if (contrast < o.min_edge_contrast || sd_lo > 0.06 * contrast || sd_hi > 0.06 * contrast) continue;
      // The first crossings of 10% and 90% outward from the centre.
      auto crossing = [&](double level, int direction) {
        for (int i = kSteps; i > 0 && i < 2 * kSteps; i += direction) {
          const double a = p[i], b = p[i + direction];
          if ((a - level) * (b - level) <= 0 && a != b) return (i - kSteps + direction * (level - a) / (b - a)) / 4.0;
        }
        return std::nan("");
      };
      const double at_lo = p[kSteps] > lo + 0.1 * contrast ? crossing(lo + 0.1 * contrast, -1) : std::nan("");
      const double at_hi = p[kSteps] < lo + 0.9 * contrast ? crossing(lo + 0.9 * contrast, 1) : std::nan("");
      if (std::isfinite(at_lo) && std::isfinite(at_hi) && at_hi > at_lo) widths.push_back(at_hi - at_lo);
    }
  }
}

// Mean luminance step across the JPEG grid's block boundaries over that inside blocks, of the steps
// of at most 12 (where the blocks show: object edges would swamp them).
double Blockiness(const cv::Mat& rgb) {
  const cv::Mat y = Luminance(rgb);
  double across = 0, inside = 0;
  long n_across = 0, n_inside = 0;
  auto add = [&](double d, bool boundary) {
    if (d > 12) return;
    (boundary ? across : inside) += d;
    ++(boundary ? n_across : n_inside);
  };
  for (int v = 0; v < y.rows - 1; ++v) {
    for (int u = 0; u < y.cols - 1; ++u) {
      add(std::abs(y.at<float>(v, u + 1) - y.at<float>(v, u)), u % kJpegBlock == kJpegBlock - 1);
      add(std::abs(y.at<float>(v + 1, u) - y.at<float>(v, u)), v % kJpegBlock == kJpegBlock - 1);
    }
  }
  return n_across > 0 && inside > 0 ? (across / n_across) / (inside / n_inside) : 1;
}

// The JPEG quality whose luminance quantization steps the frames' DCT coefficients sit on: a
// decoded JPEG's 8x8 blocks hold coefficients that are multiples of the quantization table's steps
// (IJG's base table scaled by the quality). For each quality, the mean of cos(2 pi c / step) over
// the low-frequency coefficients |c| >= 2 scores how well they sit on its grid; a step that divides
// the true one scores as well, so the lowest quality within 0.9 of the best is taken. 0 when no
// quality scores 0.3.
int DctQuality(const std::vector<sim::SensorFrame>& frames) {
  // IJG's luminance base table at the coefficients used: (row, col, entry).
  constexpr int kUsed[][3] = {{0, 1, 11}, {1, 0, 12}, {1, 1, 12}, {0, 2, 10}, {2, 0, 14}, {1, 2, 14}, {2, 1, 13}};
  std::vector<std::pair<int, double>> values;  // (which, coefficient)
  for (const sim::SensorFrame& f : frames) {
    cv::Mat ycc, y;
    cv::cvtColor(f.rgb, ycc, cv::COLOR_RGB2YCrCb);
    cv::extractChannel(ycc, y, 0);
    y.convertTo(y, CV_32FC1, 1.0, -128.0);
    cv::Mat coefficients;
    for (int by = 0; by + kJpegBlock <= y.rows; by += kJpegBlock) {
      for (int bx = 0; bx + kJpegBlock <= y.cols; bx += kJpegBlock) {
        cv::dct(y(cv::Rect(bx, by, kJpegBlock, kJpegBlock)), coefficients);
        for (int i = 0; i < 7; ++i) {
          const double c = coefficients.at<float>(kUsed[i][0], kUsed[i][1]);
          if (std::abs(c) >= 2) values.emplace_back(i, c);
        }
      }
    }
  }
  if (values.size() < 200) return 0;
  std::vector<double> score(101, 0);
  double best = 0;
  for (int q = 5; q <= 98; ++q) {
    const double scale = q < 50 ? 5000.0 / q : 200.0 - 2 * q;
    double sum = 0;
    for (const auto& [i, c] : values) {
      const double step = std::max(1.0, std::floor((kUsed[i][2] * scale + 50) / 100));
      sum += std::cos(2 * M_PI * c / step);
    }
    score[q] = sum / values.size();
    best = std::max(best, score[q]);
  }
  if (best < 0.3) return 0;
  for (int q = 5; q <= 98; ++q) {
    if (score[q] >= 0.9 * best) return q;
  }
  return 0;
}

// The model's image of a flat grey frame, or of ideal steps: its noise and compression only, at
// gain 1 (no exposure, white balance, vignetting, lens or motion: the estimators measure none).
sim::ColourCameraOptions SensorPart(const sim::ColourCameraOptions& m) {
  sim::ColourCameraOptions o;
  o.read_noise_r = m.read_noise_r, o.read_noise_g = m.read_noise_g, o.read_noise_b = m.read_noise_b;
  o.shot_noise_r = m.shot_noise_r, o.shot_noise_g = m.shot_noise_g, o.shot_noise_b = m.shot_noise_b;
  o.jpeg_quality = m.jpeg_quality;
  return o;
}

sim::SensorFrame Synthetic(cv::Mat rgb) {
  sim::SensorFrame f;
  f.intrinsics = sim::CameraIntrinsics::FromFovy(M_PI / 3, rgb.cols, rgb.rows);
  f.rgb = std::move(rgb);
  f.camera = "model";
  return f;
}

// Box-filtered straight steps (60 -> 190) at several angles and subpixel offsets, 8x supersampled.
cv::Mat IdealSteps() {
  constexpr int kSize = 192, kSuper = 8;
  cv::Mat fine(kSize * kSuper, kSize * kSuper, CV_8UC3), out;
  const int cells = 4, cell = kSize / cells;
  for (int cy = 0; cy < cells; ++cy) {
    for (int cx = 0; cx < cells; ++cx) {
      const double angle = (cy * cells + cx) * 0.37, nx = std::cos(angle), ny = std::sin(angle), offset = 0.13 * (cx + 2 * cy);
      for (int y = 0; y < cell * kSuper; ++y) {
        for (int x = 0; x < cell * kSuper; ++x) {
          const double px = (x + 0.5) / kSuper - cell / 2.0, py = (y + 0.5) / kSuper - cell / 2.0;
          const unsigned char level = px * nx + py * ny > offset ? 190 : 60;
          fine.at<cv::Vec3b>(cy * cell * kSuper + y, cx * cell * kSuper + x) = cv::Vec3b(level, level, level);
        }
      }
    }
  }
  cv::resize(fine, out, cv::Size(kSize, kSize), 0, 0, cv::INTER_AREA);
  return out;
}

}  // namespace

void ColourFitOptions::Validate() const {
  SEEKSIM_THROW_UNLESS(bin_width >= 1 && bin_width <= 128, "colour fit: bin_width " << bin_width << " must be in [1, 128]");
  SEEKSIM_THROW_UNLESS(min_blocks >= 1, "colour fit: min_blocks " << min_blocks << " must be >= 1");
  SEEKSIM_THROW_UNLESS(block_percentile > 0 && block_percentile < 1, "colour fit: block_percentile must be in (0, 1)");
  SEEKSIM_THROW_UNLESS(edge_percentile > 0 && edge_percentile < 1, "colour fit: edge_percentile must be in (0, 1)");
  SEEKSIM_THROW_UNLESS(min_edge_contrast > 0 && min_edges >= 1, "colour fit: min_edge_contrast and min_edges must be positive");
  base.Validate("colour fit base");
}

ColourMeasurement MeasureColour(const std::vector<sim::SensorFrame>& frames, const ColourFitOptions& o) {
  o.Validate();
  SEEKSIM_THROW_UNLESS(!frames.empty(), "colour fit: no frames");
  std::vector<BlockNoise> blocks;
  std::vector<double> widths;
  ColourMeasurement m;
  double blockiness = 0;
  for (const sim::SensorFrame& f : frames) {
    SEEKSIM_THROW_UNLESS(!f.rgb.empty() && f.rgb.type() == CV_8UC3 && f.rgb.cols >= 4 * kBlock && f.rgb.rows >= 4 * kBlock,
                         "colour fit: the frame of camera '" << f.camera << "' has no colour image of at least 32x32");
    CollectBlocks(f.rgb, blocks);
    CollectEdges(f.rgb, o, widths);
    blockiness += Blockiness(f.rgb) / frames.size();
  }
  m.nlf = BinBlocks(blocks, o);
  m.edges = static_cast<int>(widths.size());
  m.edge_spread_px = m.edges >= o.min_edges ? Percentile(widths, o.edge_percentile) : 0;
  m.blockiness = blockiness;
  m.jpeg_quality = blockiness > 1.04 ? DctQuality(frames) : 0;
  return m;
}

void ModelNlf(const sim::ColourCameraOptions& model, std::vector<NlfBin>& bins, const ColourFitOptions& o) {
  const sim::ColourCameraOptions sensor = SensorPart(model);
  // One flat frame per distinct intensity, its blocks all of the bin.
  std::map<int, std::vector<BlockNoise>> by_level;
  for (NlfBin& bin : bins) {
    const int level = static_cast<int>(std::lround(bin.intensity));
    if (!by_level.count(level)) {
      sim::SensorFrame f = Synthetic(cv::Mat(256, 256, CV_8UC3, cv::Scalar::all(level)));
      sim::ApplyColourCamera(sensor, 0x5eed0000u + static_cast<unsigned>(level), nullptr, f);
      CollectBlocks(f.rgb, by_level[level]);
    }
    std::vector<double> sigmas;
    for (const BlockNoise& b : by_level[level]) {
      if (b.channel == bin.channel) sigmas.push_back(b.sigma);
    }
    bin.model = Percentile(sigmas, o.block_percentile);
  }
}

double ModelEdgeSpread(const sim::ColourCameraOptions& model, const ColourFitOptions& o) {
  sim::ColourCameraOptions optics = SensorPart(model);
  optics.blur_sigma_px = model.blur_sigma_px;
  std::vector<double> widths;
  for (unsigned key = 1; key <= 3; ++key) {
    sim::SensorFrame f = Synthetic(IdealSteps());
    sim::ApplyColourCamera(optics, key, nullptr, f);
    CollectEdges(f.rgb, o, widths);
  }
  return widths.empty() ? 0 : Percentile(widths, o.edge_percentile);
}

double NlfError(const std::vector<NlfBin>& bins) {
  double worst = 0;
  for (const NlfBin& b : bins) {
    if (b.sigma > 0) worst = std::max(worst, std::abs(b.model - b.sigma) / b.sigma);
  }
  return worst;
}

ColourFit FitColourCamera(const std::vector<sim::SensorFrame>& frames, const std::vector<sim::SensorFrame>& holdout,
                          const ColourFitOptions& o) {
  ColourFit fit;
  fit.measured = MeasureColour(frames, o);
  SEEKSIM_THROW_UNLESS(!fit.measured.nlf.empty(), "colour fit: no intensity bin has " << o.min_blocks << " unclipped 16x16 blocks");
  SEEKSIM_THROW_UNLESS(fit.measured.edges >= o.min_edges,
                       "colour fit: " << fit.measured.edges << " strong straight edges found, " << o.min_edges << " needed");
  sim::ColourCameraOptions m = o.base;
  m.jpeg_quality = fit.measured.jpeg_quality;

  // What the estimator reads of white noise of each sigma through the model's rounding and
  // compression; each bin's measured sigma inverted through it is the sensor's.
  std::vector<double> grid, read_out;
  for (double sigma = 0; sigma <= 12.0001; sigma += 0.1) {
    sim::ColourCameraOptions white;
    white.read_noise_r = white.read_noise_g = white.read_noise_b = sigma;
    white.jpeg_quality = m.jpeg_quality;
    std::vector<NlfBin> probe = {NlfBin{1, 128, 0, 0, 0}};
    ModelNlf(white, probe, o);
    grid.push_back(sigma);
    read_out.push_back(std::max(probe[0].model, read_out.empty() ? 0.0 : read_out.back()));  // keep it monotone
  }
  auto invert = [&](double measured) {
    for (size_t i = 1; i < grid.size(); ++i) {
      if (read_out[i] >= measured && read_out[i] > read_out[i - 1]) {
        return grid[i - 1] + (grid[i] - grid[i - 1]) * (measured - read_out[i - 1]) / (read_out[i] - read_out[i - 1]);
      }
    }
    return grid.back();
  };
  // sigma^2 = read^2 + shot I per channel, by the smallest largest relative error over the bins.
  double* read[] = {&m.read_noise_r, &m.read_noise_g, &m.read_noise_b};
  double* shot[] = {&m.shot_noise_r, &m.shot_noise_g, &m.shot_noise_b};
  for (int c = 0; c < 3; ++c) {
    std::vector<std::pair<double, double>> points;  // intensity, sensor sigma
    for (const NlfBin& b : fit.measured.nlf) {
      if (b.channel == c) points.emplace_back(b.intensity, invert(b.sigma));
    }
    double best = INFINITY;
    for (double r = 0; r <= 12.0001; r += 0.02) {
      for (double k = 0; k <= 0.5001; k += 0.001) {
        double worst = 0;
        for (const auto& [intensity, sigma] : points) {
          worst = std::max(worst, std::abs(std::sqrt(r * r + k * intensity) - sigma) / std::max(sigma, 1e-3));
          if (worst >= best) break;
        }
        if (worst < best) best = worst, *read[c] = r, *shot[c] = k;
      }
    }
  }
  ModelNlf(m, fit.measured.nlf, o);
  fit.nlf_error_max = NlfError(fit.measured.nlf);

  // The PSF: the sigma whose simulated steps spread as the frames' edges do (spread grows with sigma).
  double lo = 0, hi = 6;
  for (int i = 0; i < 14; ++i) {
    m.blur_sigma_px = 0.5 * (lo + hi);
    (ModelEdgeSpread(m, o) < fit.measured.edge_spread_px ? lo : hi) = m.blur_sigma_px;
  }
  m.blur_sigma_px = 0.5 * (lo + hi) < 0.05 ? 0 : 0.5 * (lo + hi);
  fit.model_edge_spread_px = ModelEdgeSpread(m, o);
  fit.fitted = m;
  fit.fitted.Validate("colour fit");

  if (!holdout.empty()) {
    fit.holdout = MeasureColour(holdout, o);
    ModelNlf(m, fit.holdout->nlf, o);
    fit.holdout_nlf_error_max = NlfError(fit.holdout->nlf);
    fit.edge_spread_error_px = std::abs(fit.model_edge_spread_px - fit.holdout->edge_spread_px);
  }
  return fit;
}

}  // namespace seeksim::scenarios
