#include "detector/fusion/paper_candidates.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"

namespace seeksim::detector::fusion {

PaperCandidateOptions PaperCandidateOptions::Literal() {
  PaperCandidateOptions o;
  o.close_px = 0;
  o.inner_contours = false;
  o.min_rect_fill = 0;
  return o;
}

void PaperCandidateOptions::Validate() const {
  SEEKSIM_THROW_UNLESS(blur_px >= 1 && blur_px % 2 == 1 && blur_px <= 31, "paper candidates: blur_px " << blur_px << " must be odd, in [1, 31]");
  SEEKSIM_THROW_UNLESS(canny_low > 0 && canny_low < canny_high && std::isfinite(canny_high),
                       "paper candidates: Canny thresholds " << canny_low << " and " << canny_high << " must satisfy 0 < low < high");
  SEEKSIM_THROW_UNLESS(close_px >= 0 && close_px <= 31, "paper candidates: close_px " << close_px << " must be in [0, 31]");
  SEEKSIM_THROW_UNLESS(approx_fraction > 0 && approx_fraction < 0.5, "paper candidates: approx_fraction " << approx_fraction << " must be in (0, 0.5)");
  SEEKSIM_THROW_UNLESS(min_rect_fill >= 0 && min_rect_fill <= 1, "paper candidates: min_rect_fill " << min_rect_fill << " must be in [0, 1]");
  SEEKSIM_THROW_UNLESS(min_area_fraction > 0 && min_area_fraction < max_area_fraction && std::isfinite(max_area_fraction),
                       "paper candidates: the area filter [" << min_area_fraction << ", " << max_area_fraction << "] must satisfy 0 < min < max");
}

namespace {

// The contour's four corners: approxPolyDP's convex quadrilateral, or else the minimum-area rectangle of
// the contour's hull where the hull fills at least min_rect_fill of it (a box with a side face in view).
// Empty where neither is.
std::vector<cv::Point> Quadrilateral(const std::vector<cv::Point>& contour, const PaperCandidateOptions& o) {
  std::vector<cv::Point> corners;
  cv::approxPolyDP(contour, corners, o.approx_fraction * cv::arcLength(contour, true), true);
  if (corners.size() == 4 && cv::isContourConvex(corners)) return corners;
  corners.clear();
  if (o.min_rect_fill <= 0) return corners;
  std::vector<cv::Point> hull;
  cv::convexHull(contour, hull);
  const cv::RotatedRect rect = cv::minAreaRect(hull);
  if (rect.size.area() <= 0 || cv::contourArea(hull) < o.min_rect_fill * rect.size.area()) return corners;
  cv::Point2f k[4];
  rect.points(k);
  for (const cv::Point2f& p : k) corners.emplace_back(cvRound(p.x), cvRound(p.y));
  if (!cv::isContourConvex(corners)) corners.clear();
  return corners;
}

}  // namespace

std::vector<PaperCandidate> FindPaperCandidates(const cv::Mat& rgb, double expected_area_px, const PaperCandidateOptions& o) {
  o.Validate();
  SEEKSIM_THROW_UNLESS(!rgb.empty() && rgb.type() == CV_8UC3, "paper candidates: the image must be a non-empty 8-bit RGB image");
  SEEKSIM_THROW_UNLESS(expected_area_px > 0 && std::isfinite(expected_area_px),
                       "paper candidates: the expected area " << expected_area_px << " px must be positive");
  cv::Mat grey, blurred, edges;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  cv::GaussianBlur(grey, blurred, cv::Size(o.blur_px, o.blur_px), 0);
  cv::Canny(blurred, edges, o.canny_low, o.canny_high);
  if (o.close_px > 0) cv::morphologyEx(edges, edges, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(o.close_px, o.close_px)));
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(edges, contours, o.inner_contours ? cv::RETR_LIST : cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  std::vector<PaperCandidate> found;
  for (std::vector<cv::Point>& contour : contours) {
    PaperCandidate c;
    c.corners = Quadrilateral(contour, o);
    if (c.corners.empty()) continue;
    c.area_px = cv::contourArea(c.corners);
    if (c.area_px < o.min_area_fraction * expected_area_px || c.area_px > o.max_area_fraction * expected_area_px) continue;
    c.rect = cv::minAreaRect(contour);
    c.centre = c.rect.center;
    c.contour = std::move(contour);
    found.push_back(std::move(c));
  }
  auto misfit = [&](const PaperCandidate& c) { return std::abs(std::log(c.area_px / expected_area_px)); };
  std::stable_sort(found.begin(), found.end(), [&](const PaperCandidate& a, const PaperCandidate& b) { return misfit(a) < misfit(b); });
  std::vector<PaperCandidate> out;
  for (PaperCandidate& c : found) {
    const bool overlaps = std::any_of(out.begin(), out.end(), [&](const PaperCandidate& kept) {
      return cv::pointPolygonTest(kept.corners, c.centre, false) >= 0 || cv::pointPolygonTest(c.corners, kept.centre, false) >= 0;
    });
    if (!overlaps) out.push_back(std::move(c));
  }
  return out;
}

}  // namespace seeksim::detector::fusion
