#pragma once
// A depth sensor's noise measured on captured frames and fitted to the sensor model's terms
// (sim/sensor_noise.h), so a scenario can use a real sensor's noise (`sensor_noise: FILE`):
//  - the residuals on large planes (walls, floor, table, desk): inverse depth is affine in the pixel
//    coordinates on a plane, so its second difference along a row or column, w(x) - (w(x-k) +
//    w(x+k)) / 2, is noise alone, whatever the plane's extent or the segmentation's errors. Binned by
//    the plane's depth, each bin's residual sigma at lags k = 1, 2, 3, 4 px is the standard deviation
//    without outliers (the central 96%, then clipped at 3.5 sigma);
//  - the depth step of the disparity quantization in each bin (the median gap between neighbouring
//    distinct depth values), fitted as step = z^2 / (fx * baseline * subpixel) with the base model's
//    baseline, giving `subpixel`;
//  - the lateral smoothing L and each bin's per-pixel sigma, by running the sensor model: on every
//    real sensor measured the residual grows with the lag (the noise is correlated over a few pixels,
//    as the block matching's window that also flattens small relief makes it) and the quantization
//    adds its own share. For each L (0-6 px) each bin's sigma is the one whose simulated residuals
//    (a patch of a plane at the bin's depth and slope, ApplySensorNoise with that sigma, L and the
//    frames' quantization) match the measured ones on average over the lags; L is the one with the
//    smallest misfit over all bins. Then sigma(z) = c + q z^2 by weighted least squares of the bins'
//    sigmas (c, q >= 0, relative weights), and the fitted model's residuals are simulated once more
//    against the measured ones (`residual_error`);
//  - dropout at depth edges: of the jumps of more than edge_jump (relative) between valid pixels at
//    most 6 px apart along a row, the fraction with a missing pixel between them, f; the model drops
//    each of an edge's two pixels with probability p, so p = 1 - sqrt(1 - f).
// The segmentation is the captured frames' (frame_command.h's defaults are passed in).

#include <array>
#include <string>
#include <vector>

#include "detector/graph/plane_segmentation.h"
#include "sim/rgbd_frame.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios {

struct NoiseFitOptions {
  double bin_width = 0.25;        // m of depth per bin
  int min_bin_points = 400;       // points for a bin to count
  int min_plane_points = 1500;    // pixels of the segmented grid for a plane to count
  double min_plane_extent = 0.3;  // m, the plane's shorter side
  sim::SensorNoiseOptions base = sim::SensorNoiseOptions::Xtion();  // the fields not fitted, and edge_jump, baseline
  detector::graph::SegmentationOptions segmentation;
  void Validate() const;
};

struct NoiseBin {
  double z = 0;                   // m, the bin's mean depth
  int points = 0;
  std::array<double, 4> lag_sigma{};  // m, the residuals' sigma at lags 1, 2, 3, 4 px
  std::array<double, 4> model_lag_sigma{};  // m, the same from the fitted model (sigma(z), L, quantization)
  double slope_u = 0, slope_v = 0;    // 1/m per pixel: the planes' mean |d(1/z)/du|, |d(1/z)/dv|
  double sigma = 0;               // m, measured: the per-pixel sigma before quantization and smoothing's correlation
  double fitted = 0;              // m, c + q z^2 of the fit
  double model = 0;               // m, the base model's sigma(z)
  double step = 0;                // m, measured quantization step (0 when not resolved)
  double model_step = 0;          // m, the base model's step at the frames' focal length
};

struct NoiseFit {
  std::vector<NoiseBin> bins;
  int planes = 0;                 // planes used
  double sigma_const = 0, sigma_quadratic = 0;
  double max_relative_error = 0;  // max over bins of |fitted - sigma| / sigma
  double lateral_length_px = 0;   // the fitted lateral smoothing's length L
  double residual_error = 0;      // max over bins and lags of |model's - measured residual sigma| / measured
  std::array<double, 4> residual_error_by_lag{};  // the same at each lag (1, 2, 3, 4 px), max over bins
  double edge_gap_fraction = 0;   // f above
  int edges = 0;
  double fx = 0;                  // the frames' mean focal length
  sim::SensorNoiseOptions fitted; // base with c, q, subpixel (when resolved) and edge_dropout replaced
};

// Frames in their camera frame (X_BC is not used). Throws when no bin has enough plane points.
NoiseFit FitSensorNoise(const std::vector<sim::SensorFrame>& frames, const NoiseFitOptions& options = {});

}  // namespace seeksim::scenarios
