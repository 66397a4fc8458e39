#pragma once
// Seed 001's texture sensor as section 4.1.3 writes it, for the paper profile
// (issue 38): each of the template views compared against the overlapping
// patches of the candidate's region by the sum of squared differences
// (cv::matchTemplate with TM_SQDIFF), its extremes found by cv::minMaxLoc.
// The output is the best match, 1 - RMS difference / 255 over the pixels and
// channels: 1 for an exact match, lower the more the images differ.
//
// The paper profile matches in colour (section 4.1.3 says nothing of grey,
// which it names for the shape sensor, and its templates are photographs):
// in grey, a grey patch of the box's luminance matched its print nearly as
// well as the box did (issue 38: texture T->Found 0.047 in grey, 0.827 in
// colour, docs/measured.md). Grey images work too, the templates and the
// image alike.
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
  // Templates: faces of the box, the five views, all RGB (CV_8UC3) or all grey (CV_8UC1).
  explicit PaperTextureSensor(const std::vector<cv::Mat>& faces);
  // The best match of any template over the face `face` of `image` (the candidate's rectangle; of the
  // templates' type): the
  // template scaled to the rectangle's size, the region around it turned upright with a margin of a
  // tenth of its long side to search over, both ways round. 0 where the rectangle is empty.
  double Score(const cv::Mat& image, const cv::RotatedRect& face) const;

 private:
  std::vector<cv::Mat> faces_;
};

}  // namespace seeksim::detector::fusion
