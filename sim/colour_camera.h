#pragma once
// A colour camera's image formation, applied to a perfect rendered frame: what a webcam-class
// Bayer sensor with a small lens adds to the scene's light. In the order light meets them:
//  - motion blur: the image integrates over the exposure time exposure_time_s while the camera
//    moves with the frame's velocity (SensorFrame::V_C); each pixel is averaged along its optical
//    flow, from the frame's depth or, without one, a plane at motion_blur_depth_m;
//  - lens distortion (k1, k2, p1, p2, k3): the pinhole render remapped (sim/lens_distortion.h);
//    the frame's intrinsics then carry the calibration;
//  - optical blur: a Gaussian PSF of blur_sigma_px, and defocus for frames with depth: the PSF
//    widens by defocus_px_per_diopter pixels per dioptre |1/z - 1/defocus_focus_m|;
//  - vignetting: the light falls off as 1 - vignetting (r / r_corner)^2;
//  - white balance: with auto_white_balance, the red and blue gains that make the frame's mean grey
//    (grey world, clamped to [0.5, 2]); then each is scaled by exp(N(0, white_balance_sigma)) per
//    frame (the camera misjudging the light's colour);
//  - exposure: a gain m multiplies the signal. With auto_exposure, m brings the frame's mean
//    luminance to exposure_target (clamped to [exposure_min, exposure_max]), following a change
//    of the scene with a first-order lag of exposure_lag_s when frames come in a sequence
//    (ColourCameraState); a first frame is exposed as if settled;
//  - signal-dependent noise per channel c: variance m^2 read_noise_c^2 + m shot_noise_c I, with
//    I the exposed signal in 8-bit units (a Poisson-Gaussian sensor whose gain m rises as the
//    light falls), then the 8-bit range;
//  - JPEG compression at jpeg_quality (0 = off).
// Every field is off at its default. Each frame takes one key from the caller (sensor_noise.h
// draws it); the streams of its draws are keyed by it, so a seeded frame is the same on rerun
// whatever the thread count.

#include <cstdint>
#include <limits>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/option_schema.h"
#include "sim/rgbd_frame.h"

namespace seeksim::sim {

struct ColourCameraOptions {
  double read_noise_r = 0, read_noise_g = 0, read_noise_b = 0;  // 8-bit units at gain 1
  double shot_noise_r = 0, shot_noise_g = 0, shot_noise_b = 0;  // variance per 8-bit unit of signal at gain 1
  double blur_sigma_px = 0;          // Gaussian PSF sigma
  double defocus_focus_m = 0;        // focus distance; 0 = no defocus
  double defocus_px_per_diopter = 0; // PSF sigma (px) per dioptre of defocus
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;  // OpenCV lens distortion
  double vignetting = 0;             // fraction of light lost at the image corner
  bool auto_white_balance = false;   // grey-world gains per frame
  double white_balance_sigma = 0;    // sigma of ln(gain) of red and blue per frame
  bool auto_exposure = false;
  double exposure_target = 110;      // mean luminance auto-exposure aims at, 8-bit units
  double exposure_lag_s = 0.3;       // time constant of auto-exposure
  double exposure_min = 0.25, exposure_max = 8;  // range of the gain m
  int jpeg_quality = 0;              // 1-100; 0 = not compressed
  double exposure_time_s = 0;        // for motion blur; 0 = none
  double motion_blur_depth_m = 1.0;  // depth assumed for the flow of frames without depth

  bool enabled() const;
  bool noisy() const { return read_noise_r > 0 || read_noise_g > 0 || read_noise_b > 0 || shot_noise_r > 0 || shot_noise_g > 0 || shot_noise_b > 0; }
  LensDistortion distortion() const { return {k1, k2, p1, p2, k3}; }
  // The noise's sigma in channel c (0 = red) at exposed signal `signal` (8-bit units) and gain m.
  double NoiseSigma(int c, double signal, double gain = 1) const;
  // Throws seeksim::Error naming `where`, the field and its value when one is out of its bounds.
  void Validate(const std::string& where = "noise") const;
};

// The fields' table: names (as in a sensor preset file), bounds and docs.
const options::Schema<ColourCameraOptions>& ColourCameraSchema();

// What a camera carries from frame to frame: the auto-exposure's gain, and when it was set.
struct ColourCameraState {
  double gain = 0;  // 0 = no frame yet
  double time = std::numeric_limits<double>::quiet_NaN();
};

// What ApplyColourCamera did to the frame (for tests and reports).
struct ColourCameraApplied {
  double gain = 1;                    // the exposure gain m
  double white_balance[3] = {1, 1, 1};
  double motion_blur_px = 0;          // the largest flow over the exposure
};

// Applies the model to `frame` in place, `labels` remapped with the lens. Frames without colour
// are left alone. `state` (may be null) carries auto-exposure between frames of one camera.
ColourCameraApplied ApplyColourCamera(const ColourCameraOptions& options, std::uint64_t key, ColourCameraState* state,
                                      SensorFrame& frame, const std::vector<cv::Mat*>& labels = {});

// The seed of stream `pass`, row `row` of a frame keyed by `key` (SplitMix64's finalizer over the
// three): the noise models' per-row streams.
std::uint64_t NoiseStreamSeed(std::uint64_t key, std::uint64_t pass, int row);

}  // namespace seeksim::sim
