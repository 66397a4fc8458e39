#pragma once
// Seed 001's texture sensor (section 4.1.3): matchTemplate with squared
// differences (normalized) against five template views of the box, each
// resized to the scale the camera's distance implies; best = minimum of
// minMaxLoc over the region, score = 1 - best. Runs at half resolution.

#include <opencv2/core.hpp>
#include <vector>

#include "detector/fusion/image_region.h"

namespace seeksim::detector::fusion {

class TextureSensor {
 public:
  // Templates: RGB views of the box seen from `reference_distance` metres.
  TextureSensor(const std::vector<cv::Mat>& templates_rgb, double reference_distance);

  struct Prepared {
    std::vector<cv::Mat> responses;  // TM_SQDIFF_NORMED map per template (half resolution)
    std::vector<cv::Size> sizes;     // template size per map (half resolution)
  };
  Prepared Prepare(const cv::Mat& rgb, double distance) const;
  // Score in [0, 1]: 1 - the least squared difference of a template placed inside roi.
  double Score(const Prepared& prepared, const ImageRegion& region) const;

 private:
  std::vector<cv::Mat> templates_;
  double reference_distance_;
};

}  // namespace seeksim::detector::fusion
