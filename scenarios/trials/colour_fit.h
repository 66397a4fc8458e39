#pragma once
// A colour camera measured on captured frames and fitted to the colour camera model's terms
// (sim/colour_camera.h), so a scenario can use a real camera (`sensor_noise: FILE`):
//  - the noise level function (NLF) per channel: each unclipped 16x16 block gives its mean and the
//    RMS of its finest diagonal wavelet band (HH = (a - b - c + d) / 2 over its 2x2 cells: white
//    noise's sigma, and little of smooth shading or straight edges); in each intensity bin the 5th
//    percentile of its blocks' values is the noise's (texture only adds). What the estimator reads
//    of white noise through the model's own rounding and compression is simulated, each bin's
//    measured sigma is inverted through it, and sigma^2 = read^2 + shot I is fitted per channel by
//    the smallest largest relative error over the bins. The model's NLF (ModelNlf) is measured by
//    the same estimator on flat frames the model made;
//  - the edge spread: at strong straight edges (gradient maxima with flat sides, contrast >= 40),
//    the 10-90% rise of the luminance profile across the edge; the 25th percentile over the edges
//    (the sharpest, a step's, show the PSF; blurred objects only widen). The PSF's sigma is the one
//    whose simulated steps (box-filtered edges at many angles and offsets, through the model) give
//    the same spread;
//  - the JPEG quality: the blockiness (mean small luminance step across 8x8 block boundaries over
//    that inside blocks) tells whether the frames were compressed; if so, the quality is the one
//    whose quantization steps the luminance DCT coefficients of the 8x8 blocks sit on (IJG's table);
//  - vignetting is not fitted (it needs a smooth surface reaching the corners, which no frame of
//    `../shared/real/` has): the model keeps the base's.
// Frames of one camera at one setting; colour only is read.

#include <optional>
#include <string>
#include <vector>

#include "sim/colour_camera.h"
#include "sim/rgbd_frame.h"

namespace seeksim::scenarios {

struct ColourFitOptions {
  int bin_width = 16;            // 8-bit units of intensity per NLF bin
  int min_blocks = 25;           // blocks for a bin to count
  double block_percentile = 0.05;  // of the blocks of a bin
  double min_edge_contrast = 40;
  double edge_percentile = 0.25;
  int min_edges = 30;
  sim::ColourCameraOptions base;  // the fields not fitted
  void Validate() const;
};

struct NlfBin {
  int channel = 0;               // 0 = red
  double intensity = 0;          // the bin's mean block intensity, 8-bit units
  int blocks = 0;
  double sigma = 0;              // measured, 8-bit units
  double model = 0;              // the model's, by the same estimator (filled by ModelNlf)
};

// What frames show by the estimators above.
struct ColourMeasurement {
  std::vector<NlfBin> nlf;
  double edge_spread_px = 0;     // the edges' 10-90% rise (0 when fewer than min_edges)
  int edges = 0;
  double blockiness = 1;         // 1: no block grid
  int jpeg_quality = 0;          // the DCT grid's quality, 0 when not compressed
};

ColourMeasurement MeasureColour(const std::vector<sim::SensorFrame>& frames, const ColourFitOptions& options = {});
// The model's NLF in `bins` (their channel and intensity), by the same estimator: fills `model`.
void ModelNlf(const sim::ColourCameraOptions& model, std::vector<NlfBin>& bins, const ColourFitOptions& options = {});
// The edge spread of the model's image of ideal steps.
double ModelEdgeSpread(const sim::ColourCameraOptions& model, const ColourFitOptions& options = {});
// max over bins of |model - sigma| / sigma.
double NlfError(const std::vector<NlfBin>& bins);

struct ColourFit {
  ColourMeasurement measured;          // on the fitted frames, `model` filled for the fitted model
  sim::ColourCameraOptions fitted;     // base with read, shot, blur and jpeg replaced
  double nlf_error_max = 0;            // on the fitted frames
  double model_edge_spread_px = 0;
  std::optional<ColourMeasurement> holdout;  // on held-out frames, `model` filled
  double holdout_nlf_error_max = 0;
  double edge_spread_error_px = 0;     // |model's - holdout's|
};

// Throws when the frames have no bin with enough blocks or too few edges.
ColourFit FitColourCamera(const std::vector<sim::SensorFrame>& frames, const std::vector<sim::SensorFrame>& holdout = {},
                          const ColourFitOptions& options = {});

}  // namespace seeksim::scenarios
