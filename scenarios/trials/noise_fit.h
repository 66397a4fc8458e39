#pragma once
// A depth sensor's noise measured on captured frames and fitted to the sensor model's terms
// (sim/sensor_noise.h), so a scenario can use a real sensor's noise (`sensor_noise: FILE`):
//  - axial noise sigma(z) = c + q z^2, from the residuals on large planes (walls, floor, table, desk):
//    inverse depth is affine in the pixel coordinates on a plane, so its second difference along a
//    row or column is noise alone, whatever the plane's extent or the segmentation's errors; binned
//    by depth, each bin's sigma is the standard deviation without outliers (the central 96%, then
//    clipped at 3.5 sigma); weighted least squares with c, q >= 0 and relative weights;
//  - the depth step of the disparity quantization in each bin (the median gap between neighbouring
//    distinct depth values), fitted as step = z^2 / (fx * baseline * subpixel) with the base model's
//    baseline, giving `subpixel`;
//  - dropout at depth edges: of the jumps of more than edge_jump (relative) between valid pixels at
//    most 6 px apart along a row, the fraction with a missing pixel between them, f; the model drops
//    each of an edge's two pixels with probability p, so p = 1 - sqrt(1 - f).
// The segmentation is the captured frames' (frame_command.h's defaults are passed in).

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
  double sigma = 0;               // m, measured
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
  double edge_gap_fraction = 0;   // f above
  int edges = 0;
  double fx = 0;                  // the frames' mean focal length
  sim::SensorNoiseOptions fitted; // base with c, q, subpixel (when resolved) and edge_dropout replaced
};

// Frames in their camera frame (X_BC is not used). Throws when no bin has enough plane points.
NoiseFit FitSensorNoise(const std::vector<sim::SensorFrame>& frames, const NoiseFitOptions& options = {});

}  // namespace seeksim::scenarios
