#pragma once
// Seed 001's colour sensor: an HSV threshold whose bounds are learned from
// labelled images. Learner: per-channel percentiles of the target's pixels
// (robust to the few mixed pixels at its outline), then widened by a margin.
// Why not an SVM: the target is one saturated colour, so an axis-aligned box
// in HSV separates it as well as a linear SVM would, and the bounds stay
// readable and tunable as six numbers.

#include <opencv2/core.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace seeksim::detector::fusion {

struct HsvBounds {
  cv::Scalar lower{0, 0, 0};    // OpenCV HSV: H in [0, 180), S and V in [0, 255]
  cv::Scalar upper{180, 255, 255};
  nlohmann::json ToJson() const;
  static HsvBounds FromJson(const nlohmann::json& j, const std::string& source);
};

struct ColourLearnOptions {
  double low_percentile = 1.0;   // %
  double high_percentile = 99.0;  // %
  double margin = 6.0;            // added to each side, HSV units
};

// Learns bounds from RGB images and 8-bit masks of the target's pixels.
// Throws if no masked pixel is given.
HsvBounds LearnHsvBounds(const std::vector<cv::Mat>& rgb, const std::vector<cv::Mat>& masks,
                         const ColourLearnOptions& options = {});

// 255 where an RGB pixel is inside the bounds.
cv::Mat ColourMask(const cv::Mat& rgb, const HsvBounds& bounds);
// The same from the image already in HSV (cv::COLOR_RGB2HSV).
cv::Mat ColourMaskOfHsv(const cv::Mat& hsv, const HsvBounds& bounds);

}  // namespace seeksim::detector::fusion
