#include "detector/fusion/paper_candidates.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"

namespace seeksim::detector::fusion {

void PaperCandidateOptions::Validate() const {
  SEEKSIM_THROW_UNLESS(blur_px >= 1 && blur_px % 2 == 1 && blur_px <= 31, "paper candidates: blur_px " << blur_px << " must be odd, in [1, 31]");
  SEEKSIM_THROW_UNLESS(canny_low > 0 && canny_low < canny_high && std::isfinite(canny_high),
                       "paper candidates: Canny thresholds " << canny_low << " and " << canny_high << " must satisfy 0 < low < high");
  SEEKSIM_THROW_UNLESS(approx_fraction > 0 && approx_fraction < 0.5, "paper candidates: approx_fraction " << approx_fraction << " must be in (0, 0.5)");
  SEEKSIM_THROW_UNLESS(min_area_fraction > 0 && min_area_fraction < max_area_fraction && std::isfinite(max_area_fraction),
                       "paper candidates: the area filter [" << min_area_fraction << ", " << max_area_fraction << "] must satisfy 0 < min < max");
}

std::vector<PaperCandidate> FindPaperCandidates(const cv::Mat& rgb, double expected_area_px, const PaperCandidateOptions& o) {
  o.Validate();
  SEEKSIM_THROW_UNLESS(!rgb.empty() && rgb.type() == CV_8UC3, "paper candidates: the image must be a non-empty 8-bit RGB image");
  SEEKSIM_THROW_UNLESS(expected_area_px > 0 && std::isfinite(expected_area_px),
                       "paper candidates: the expected area " << expected_area_px << " px must be positive");
  cv::Mat grey, blurred, edges;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  cv::GaussianBlur(grey, blurred, cv::Size(o.blur_px, o.blur_px), 0);
  cv::Canny(blurred, edges, o.canny_low, o.canny_high);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(edges, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  std::vector<PaperCandidate> out;
  for (std::vector<cv::Point>& contour : contours) {
    PaperCandidate c;
    cv::approxPolyDP(contour, c.corners, o.approx_fraction * cv::arcLength(contour, true), true);
    if (c.corners.size() != 4 || !cv::isContourConvex(c.corners)) continue;
    c.area_px = cv::contourArea(c.corners);
    if (c.area_px < o.min_area_fraction * expected_area_px || c.area_px > o.max_area_fraction * expected_area_px) continue;
    c.rect = cv::minAreaRect(contour);
    c.centre = c.rect.center;
    c.contour = std::move(contour);
    out.push_back(std::move(c));
  }
  std::stable_sort(out.begin(), out.end(), [](const PaperCandidate& a, const PaperCandidate& b) { return a.area_px > b.area_px; });
  return out;
}

}  // namespace seeksim::detector::fusion
