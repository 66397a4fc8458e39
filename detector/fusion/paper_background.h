#pragma once
// Seed 001's background model as section 4.1.4 writes it, for the paper
// profile (issue 38): a Gaussian mixture over the empty workspace's pixel
// colours in RGB (the paper's P_BGR), each pixel's background probability the
// mixture's weighted density (equation 4), and every pixel whose density is
// below a fixed threshold taken as object, then morphology to remove clutter.
// The threshold is learned once in training: the density below which
// `quantile` of the empty workspace's own pixels fall. Beside
// background_model.h, seeksim's (the HSV cone, and the nearest component's
// distance in sigmas instead of the density).

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "detector/fusion/colour_table.h"
#include "detector/fusion/gaussian_mixture.h"

namespace seeksim::detector::fusion {

struct PaperBackgroundOptions {
  int components = 8;
  double variance_floor = 6.0;   // added standard deviation per RGB channel
  int samples_per_image = 4000;  // random pixels per training image
  double quantile = 0.005;       // of the training pixels below the threshold density
  int open_px = 3;               // morphological opening kernel
  int close_px = 5;              // closing kernel
  unsigned seed = 1;
  void Validate() const;
};

class PaperBackground {
 public:
  // Trains on RGB images (CV_8UC3) of the empty workspace. Throws seeksim::Error on no image or a bad one.
  static PaperBackground Train(const std::vector<cv::Mat>& rgb, const PaperBackgroundOptions& options = {});
  // 255 where a pixel of the RGB image is not background (after morphology).
  cv::Mat Foreground(const cv::Mat& rgb) const;
  // Equation 4's log density of an RGB colour, and the threshold below which a colour is object.
  double LogDensity(const cv::Vec3b& rgb) const { return mixture_.LogDensity(cv::Vec3d(rgb[0], rgb[1], rgb[2])); }
  double log_threshold() const { return log_threshold_; }
  const GaussianMixture& mixture() const { return mixture_; }

  nlohmann::json ToJson() const;
  // Throws naming `source`'s field on anything missing or malformed.
  static PaperBackground FromJson(const nlohmann::json& j, const std::string& source);

 private:
  void BuildTable();

  GaussianMixture mixture_;
  double log_threshold_ = 0;
  int open_px_ = 3, close_px_ = 5;
  ColourTable table_;  // log densities
};

}  // namespace seeksim::detector::fusion
