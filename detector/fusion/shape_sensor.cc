#include "detector/fusion/shape_sensor.h"

#include <opencv2/imgproc.hpp>

#include "sim/check.h"

namespace seeksim::detector::fusion {

ShapeSensor::ShapeSensor(const std::vector<cv::Mat>& template_grey, const ShapeOptions& options)
    : options_(options), orb_(cv::ORB::create(options.orb_features)) {
  SEEKSIM_THROW_UNLESS(!template_grey.empty(), "ShapeSensor: no templates");
  for (const cv::Mat& t : template_grey) {
    SEEKSIM_THROW_UNLESS(!t.empty() && t.type() == CV_8UC1, "ShapeSensor: a template is empty or not grey");
    std::vector<cv::KeyPoint> kp;
    cv::Mat d;
    orb_->detectAndCompute(t, cv::noArray(), kp, d);
    if (!d.empty()) template_descriptors_.push_back(d);
  }
  SEEKSIM_THROW_UNLESS(!template_descriptors_.empty(), "ShapeSensor: the templates give no ORB keypoints");
}

ShapeSensor::Prepared ShapeSensor::Prepare(const cv::Mat& grey, double expected_area_px) const {
  Prepared p;
  cv::Mat blurred, edges;
  cv::GaussianBlur(grey, blurred, {5, 5}, 0);
  cv::Canny(blurred, edges, 40, 120);
  cv::dilate(edges, edges, cv::Mat());  // close one-pixel gaps in the outline
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(edges, contours, cv::RETR_LIST, cv::CHAIN_APPROX_SIMPLE);
  for (const auto& contour : contours) {
    std::vector<cv::Point> hull, polygon;
    cv::convexHull(contour, hull);
    cv::approxPolyDP(hull, polygon, options_.approx_epsilon * cv::arcLength(hull, true), true);
    const double area = cv::contourArea(polygon);
    if (polygon.size() < 4 || polygon.size() > 6) continue;
    if (area < options_.min_area_ratio * expected_area_px || area > options_.max_area_ratio * expected_area_px) continue;
    p.candidates.push_back(polygon);
  }
  if (!p.candidates.empty()) orb_->detectAndCompute(grey, cv::noArray(), p.keypoints, p.descriptors);
  return p;
}

double ShapeSensor::Score(const Prepared& p, const ImageRegion& region) const {
  double best = 0;
  cv::BFMatcher matcher(cv::NORM_HAMMING, /*crossCheck=*/true);
  for (const auto& polygon : p.candidates) {
    const cv::Rect box = cv::boundingRect(polygon);
    const cv::Point centre(box.x + box.width / 2, box.y + box.height / 2);
    if (!region.Contains(centre)) continue;
    // Keypoints on the candidate, with a margin of a quarter of its size.
    const cv::Rect grown(box.x - box.width / 4, box.y - box.height / 4, box.width * 3 / 2, box.height * 3 / 2);
    cv::Mat descriptors;
    for (size_t i = 0; i < p.keypoints.size(); ++i) {
      if (grown.contains(p.keypoints[i].pt)) descriptors.push_back(p.descriptors.row(static_cast<int>(i)));
    }
    if (descriptors.rows < 4) continue;
    for (const cv::Mat& t : template_descriptors_) {
      std::vector<cv::DMatch> matches;
      matcher.match(descriptors, t, matches);
      int good = 0;
      for (const cv::DMatch& m : matches) good += m.distance <= options_.max_hamming;
      best = std::max(best, static_cast<double>(good) / std::min(descriptors.rows, t.rows));
    }
  }
  return std::min(1.0, best);
}

}  // namespace seeksim::detector::fusion
