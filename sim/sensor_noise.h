#pragma once
// A structured-light RGB-D sensor model in the manner of the ASUS Xtion PRO
// that seed 000 used, applied to a perfect rendered frame:
//  - range limits: no return nearer than min_range or beyond max_range;
//  - dropout at depth discontinuities (the projector/camera baseline shadows
//    the far side of an edge) and at grazing incidence;
//  - axial Gaussian noise with sigma(z) = depth_sigma_const + depth_sigma_quadratic * z^2;
//  - lateral smoothing (the block matching's window): the noisy depth is averaged with weights
//    exp(-|du| / L) exp(-|dv| / L) over the pixels of its own surface (a run of valid pixels with no
//    edge_jump between neighbours), L = lateral_length_px. It flattens small relief (a handle's bar)
//    and correlates the noise as a real sensor's is; the noise drawn before it is scaled so that each
//    pixel's sigma is still sigma(z);
//  - disparity quantization: z is rounded to the depth of the nearest
//    1/subpixel disparity step, disparity = fx * baseline / z;
//  - random pixel dropout; Gaussian colour noise in 8-bit units (color_sigma, constant);
//  - a colour camera's image formation (`colour`, sim/colour_camera.h): signal-dependent noise,
//    blur, lens distortion, vignetting, white balance, auto-exposure, JPEG, motion blur. Its
//    fields sit in the same preset file, by the names of ColourCameraSchema().
// Labels are ground truth and are not touched. The frame takes one draw from
// the generator passed in, which seeds a stream per image row (rows run in
// parallel); the same seed gives the same frame whatever the thread count.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "sim/colour_camera.h"
#include "sim/rgbd_frame.h"

namespace seeksim::sim {

struct SensorNoiseOptions {
  double min_range = 0.0;              // m; 0 = no limit
  double max_range = 0.0;              // m; 0 = no limit
  double depth_sigma_const = 0.0;      // m
  double depth_sigma_quadratic = 0.0;  // 1/m (sigma in m at z metres: c + q z^2)
  double baseline = 0.0;               // m, projector to IR camera; 0 = no quantization
  double subpixel = 8.0;               // disparity steps per pixel
  double lateral_length_px = 0.0;      // decay length L of the lateral smoothing; 0 = off
  double edge_jump = 0.0;              // relative depth jump that marks an edge; 0 = off
  double edge_dropout = 0.0;           // probability an edge pixel is dropped
  double grazing_start_deg = 90.0;     // incidence where grazing dropout starts
  double grazing_end_deg = 90.0;       // incidence where every pixel is dropped
  double random_dropout = 0.0;         // probability any valid pixel is dropped
  double color_sigma = 0.0;            // 8-bit units
  ColourCameraOptions colour;          // the colour camera's image formation; all off by default

  // Everything off: the frame is returned as rendered.
  static SensorNoiseOptions Perfect() { return {}; }
  // ASUS Xtion PRO-like defaults (0.8-3.5 m, 7.5 cm baseline, 1/8 px disparity,
  // ~1.5 mm noise at 1 m growing with z^2).
  static SensorNoiseOptions Xtion();
  // A webcam-class colour board camera for seed 001's Sentech ST-MC33 (its hand camera): the noise
  // and PSF fitted to real frames, the rest assumed (sensor_noise.cc says which); a colour camera
  // gives no depth (see models/README.md).
  static SensorNoiseOptions StMc33();
  // The preset names of NoisePresets(), in order: none, xtion, st_mc33.
  static const std::vector<std::string>& PresetNames();
  // "none, xtion, st_mc33 or a preset .yaml file": what a sensor model may be named, for messages.
  static std::string PresetChoices();
  // A name that FromName reads as a preset file: one ending in .yaml or .yml.
  static bool IsPresetFile(const std::string& name);
  // One of PresetNames().
  static bool IsPresetName(const std::string& name);
  // By preset name (one of PresetNames()) or a preset file (a name ending in .yaml or .yml, e.g. one
  // that `seeksim fit-noise --out` wrote). Throws on others.
  static SensorNoiseOptions FromName(const std::string& name);
  // A preset file: a YAML map of the fields below by name; fields it leaves out keep `base`'s values.
  // Throws naming the file and field of anything unknown or out of range.
  static SensorNoiseOptions Load(const std::string& path, const SensorNoiseOptions& base = Xtion());
  // Every field as YAML, in the order Load reads them, after `comment` lines ("# ...").
  std::string ToYaml(const std::string& comment = "") const;

  bool enabled() const;
  // Throws seeksim::Error naming the field and value of any invalid parameter.
  void Validate() const;
  // The axial standard deviation at depth z (before quantization).
  double DepthSigma(double z) const { return depth_sigma_const + depth_sigma_quadratic * z * z; }
  // The depth step of the disparity quantization at depth z for focal length fx (0 when off).
  double QuantizationStep(double z, double fx) const { return baseline > 0 ? z * z / (fx * baseline * subpixel) : 0; }
};

// A named sensor model. NoisePresets() is the one list of them: every loader and every verb's
// --noise reads it, so a preset added there is known everywhere.
struct NoisePreset {
  std::string name;
  std::string doc;  // one line
  SensorNoiseOptions options;
};
const std::vector<NoisePreset>& NoisePresets();

// The lateral smoothing's 1-D kernel exp(-|n| / L), |n| <= 6 L, normalized to sum 1 ({1} when L = 0).
std::vector<double> LateralKernel(double length_px);
// The correlation of the smoothed noise between pixels d apart along a row or column (1 at d = 0).
double LateralCorrelation(const std::vector<double>& kernel, int d);

// Applies the model in place: the depth terms on the pinhole render, then the colour camera
// (whose lens remaps the depth too), then color_sigma. `state` carries the colour camera's
// auto-exposure from frame to frame of one camera (null: each frame settled). Throws if the
// options are invalid or the frame has no image.
void ApplySensorNoise(const SensorNoiseOptions& options, std::mt19937_64& rng, SensorFrame& frame,
                      ColourCameraState* state = nullptr);
// The same for a rendered frame, whose labels the lens remaps with the images.
void ApplySensorNoise(const SensorNoiseOptions& options, std::mt19937_64& rng, RgbdFrame& frame,
                      ColourCameraState* state = nullptr);

}  // namespace seeksim::sim
