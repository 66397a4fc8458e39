#pragma once
// Algorithm 3 of seed 001 (lines 8 to 15), the paper profile's candidates
// (issue 38): the image to grey, a Gaussian blur, Canny's edges, the contours
// (cv::findContours), each approximated (cv::approxPolyDP) and kept where it
// is what a box's top looks like from above: a convex quadrilateral of about
// the box's area at the distance the camera's height gives (the contour
// approximation that "removes unrelated contours", and the area filter). Its
// distance is triangle similarity's (TriangleSimilarityPose in box_pose_fit.h,
// shared with seeksim's profile). The colour takes no part: this is the shape
// the paper's detector finds edges of, a box of any colour.
//
// The paper names the steps, not how a contour is closed or which contours
// count. Taken literally (Literal(): outer contours of the raw edges only),
// the steps find the box in 64 of 144 rendered views of st12_paper: Canny
// leaves one-pixel gaps where the box's edge meets its shadow's, and a box
// seen off the optical axis shows a side face, so its outline has six
// corners. The defaults close the edges, take the inner side of each closed
// outline too (the top face, where the edge between top and side is seen),
// and let the outline's minimum-area rectangle stand in for a quadrilateral
// where the outline's convex hull fills that rectangle (docs/measured.md).

#include <opencv2/core.hpp>
#include <vector>

namespace seeksim::detector::fusion {

struct PaperCandidateOptions {
  int blur_px = 5;                  // the Gaussian kernel's side (odd)
  double canny_low = 50, canny_high = 150;
  int close_px = 5;                 // a morphological closing of the edges, the square's side (0: none)
  bool inner_contours = true;       // every contour (cv::RETR_LIST), not only the outer ones
  double approx_fraction = 0.04;    // approxPolyDP's epsilon, a fraction of the contour's perimeter
  double min_rect_fill = 0.85;      // the hull's rectangle stands in where the hull fills this much of it (0: never)
  double min_area_fraction = 0.35;  // the area filter, fractions of the box top's expected area
  double max_area_fraction = 2.5;
  // Lines 8 to 15 and nothing more: no closing, outer contours, approxPolyDP's quadrilaterals only.
  static PaperCandidateOptions Literal();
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
// the nearest that area first. Where candidates overlap (the outer and inner sides of one outline), the
// one whose centre lies inside another's quadrilateral is dropped, so a box gives one candidate.
// Throws seeksim::Error on an empty image or an expected area that is not positive.
std::vector<PaperCandidate> FindPaperCandidates(const cv::Mat& rgb, double expected_area_px, const PaperCandidateOptions& options = {});

}  // namespace seeksim::detector::fusion
