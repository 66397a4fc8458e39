#pragma once
// Seed 001's background model (section 4.1.4, equation 4): a Gaussian mixture
// over the colours of the empty workspace (cv::ml::EM), in the HSV cone
// (s cos h, s sin h, v; hue means little on a grey floor): in RGB, dark
// saturated colours (the box's dark checker squares) fall inside the mixture
// of dark grey shadows and the arm; saturation separates them. A pixel whose colour
// is farther than a threshold (in sigmas) from every component is object; morphology
// removes speckle. The mixture is evaluated once on a 32^3 colour grid, so
// a frame costs one table look-up per pixel.

#include <opencv2/core.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "detector/fusion/colour_table.h"
#include "detector/fusion/gaussian_mixture.h"

namespace seeksim::detector::fusion {

struct BackgroundOptions {
  int components = 8;
  double variance_floor = 6.0;      // added standard deviation per HSV channel
  int samples_per_image = 4000;     // random pixels per training image
  double threshold_sigma = 4.0;     // foreground: farther than this from every component
  int open_px = 3;                  // morphological opening kernel
  int close_px = 5;                 // closing kernel
  unsigned seed = 1;
};

class BackgroundModel {
 public:
  // Trains on RGB images of the empty workspace. Throws on no images.
  static BackgroundModel Train(const std::vector<cv::Mat>& rgb, const BackgroundOptions& options = {});
  // 255 where a pixel is not background (after morphology).
  cv::Mat Foreground(const cv::Mat& rgb) const;
  // The same from the image already in HSV (cv::COLOR_RGB2HSV), as the detector has it.
  cv::Mat ForegroundOfHsv(const cv::Mat& hsv) const;
  double threshold() const { return threshold_; }

  nlohmann::json ToJson() const;
  static BackgroundModel FromJson(const nlohmann::json& j, const std::string& source);

 private:
  void BuildTable();
  double Distance(const cv::Vec3d& hsv) const;

  GaussianMixture mixture_;
  double threshold_ = 0;
  int open_px_ = 3, close_px_ = 5;
  ColourTable table_;  // Mahalanobis distances to the nearest component
};

}  // namespace seeksim::detector::fusion
