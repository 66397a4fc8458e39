#pragma once
// Seed 001's shape sensor (section 4.1.2 and Algorithm 3, lines 8-14): grey,
// Gaussian blur, Canny, contours with polygon approximation; candidate
// outlines are convex polygons of 4-6 corners whose area is near the box's
// expected area. ORB keypoints (SURF is not in Debian's OpenCV) inside a
// candidate are matched by Hamming distance with cross-check against the
// box templates; the score is the fraction matched.

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <vector>

#include "detector/fusion/image_region.h"

namespace seeksim::detector::fusion {

struct ShapeOptions {
  int max_hamming = 64;          // a cross-checked match must be at least this close
  double min_area_ratio = 0.3;   // candidate area / expected box area, lower bound
  double max_area_ratio = 3.0;   // upper bound
  double approx_epsilon = 0.04;  // approxPolyDP epsilon as a fraction of the perimeter
  int orb_features = 1500;
};

class ShapeSensor {
 public:
  // Templates: grey views of the box (each a crop around it).
  explicit ShapeSensor(const std::vector<cv::Mat>& template_grey, const ShapeOptions& options = {});

  struct Prepared {
    std::vector<std::vector<cv::Point>> candidates;  // convex outlines of box size
    std::vector<cv::KeyPoint> keypoints;
    cv::Mat descriptors;
  };
  // Work done once per image; expected_area_px is the box's expected image area.
  Prepared Prepare(const cv::Mat& grey, double expected_area_px) const;
  // Score in [0, 1] for the candidates whose centre lies in `roi`.
  double Score(const Prepared& prepared, const ImageRegion& region) const;

 private:
  ShapeOptions options_;
  cv::Ptr<cv::ORB> orb_;
  std::vector<cv::Mat> template_descriptors_;
};

}  // namespace seeksim::detector::fusion
