#pragma once
// Seed 001's texture sensor as section 4.1.3 writes it, for the paper profile
// (issue 38): each of the five template views compared against the
// overlapping patches of the candidate's region by the sum of squared
// differences (cv::matchTemplate with TM_SQDIFF), its extremes found by
// cv::minMaxLoc. Each template is first scaled to the size the box's top has
// in the image; it is not turned (the paper's views are what covers the
// box's turns). The output is the best match, 1 - RMS difference / 255:
// 1 for an exact match, lower the more the grey levels differ. Beside
// texture_sensor.h, seeksim's (the face rectified by the fitted pose,
// high-passed normalized correlation over the part that shows).

#include <opencv2/core.hpp>
#include <vector>

namespace seeksim::detector::fusion {

class PaperTextureSensor {
 public:
  // Templates: grey faces of the box (CV_8UC1), the five views.
  explicit PaperTextureSensor(const std::vector<cv::Mat>& faces_grey);
  // The best match of any template, scaled to `face_px` (the box top's apparent size: its long side
  // along the template's long side), over `region` of `grey`. A region smaller than the scaled template
  // is grown about its centre to hold it (within the image); where the image cannot hold it, 0.
  double Score(const cv::Mat& grey, const cv::Rect& region, cv::Size face_px) const;

 private:
  std::vector<cv::Mat> faces_;
};

}  // namespace seeksim::detector::fusion
