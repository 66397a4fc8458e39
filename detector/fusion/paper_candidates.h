#pragma once
// Algorithm 3 of seed 001 (lines 8 to 15), the paper profile's candidates
// (issue 38): the image to grey, a Gaussian blur, Canny's edges, the outer
// contours (cv::findContours), each approximated (cv::approxPolyDP) and kept
// where it is what a box's top looks like from above: a convex quadrilateral
// of about the box's area at the distance the camera's height gives (the
// contour approximation that "removes unrelated contours", and the area
// filter). Its distance is triangle similarity's (TriangleSimilarityPose in
// box_pose_fit.h, shared with seeksim's profile). The colour takes no part:
// this is the shape the paper's detector finds edges of, a box of any colour.

#include <opencv2/core.hpp>
#include <vector>

namespace seeksim::detector::fusion {

struct PaperCandidateOptions {
  int blur_px = 5;                  // the Gaussian kernel's side (odd)
  double canny_low = 50, canny_high = 150;
  double approx_fraction = 0.04;    // approxPolyDP's epsilon, a fraction of the contour's perimeter
  double min_area_fraction = 0.35;  // the area filter, fractions of the box top's expected area
  double max_area_fraction = 2.5;
  void Validate() const;
};

struct PaperCandidate {
  std::vector<cv::Point> contour;   // as findContours gave it
  std::vector<cv::Point> corners;   // its approximation: four corners
  cv::RotatedRect rect;             // the contour's minimum-area rectangle
  double area_px = 0;               // the approximation's area (Algorithm 3's AreaRectangle)
  cv::Point2f centre;
};

// The candidates of an RGB image (CV_8UC3) where the box's top face should cover `expected_area_px`,
// largest first. Throws seeksim::Error on an empty image or an expected area that is not positive.
std::vector<PaperCandidate> FindPaperCandidates(const cv::Mat& rgb, double expected_area_px, const PaperCandidateOptions& options = {});

}  // namespace seeksim::detector::fusion
