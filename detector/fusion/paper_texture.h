#pragma once
// Seed 001's texture sensor as section 4.1.3 writes it, for the paper profile
// (issue 38): each of the template views compared against the overlapping
// patches of the candidate's region by the sum of squared differences
// (cv::matchTemplate with TM_SQDIFF), its extremes found by cv::minMaxLoc.
// The output is the best match, 1 - RMS difference / 255: 1 for an exact
// match, lower the more the grey levels differ.
//
// Each template is scaled to the size the box's top has in the image, and
// the region is turned so that its long side lies along the template's (a
// rotation about its centre, not the pose's rectification), then matched
// both ways round. The paper's five views cover the box's turns; the model's
// templates are upright faces, and an unturned template matches a box turned
// by more than a few degrees no better than bare floor. Beside
// texture_sensor.h, seeksim's (the face rectified by the fitted pose,
// high-passed normalized correlation over the part that shows).

#include <opencv2/core.hpp>
#include <vector>

namespace seeksim::detector::fusion {

class PaperTextureSensor {
 public:
  // Templates: grey faces of the box (CV_8UC1), the five views.
  explicit PaperTextureSensor(const std::vector<cv::Mat>& faces_grey);
  // The best match of any template over the face `face` of `grey` (the candidate's rectangle): the
  // template scaled to the rectangle's size, the region around it turned upright with a margin of a
  // tenth of its long side to search over, both ways round. 0 where the rectangle is empty.
  double Score(const cv::Mat& grey, const cv::RotatedRect& face) const;

 private:
  std::vector<cv::Mat> faces_;
};

}  // namespace seeksim::detector::fusion
