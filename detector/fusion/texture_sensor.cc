#include "detector/fusion/texture_sensor.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"

namespace seeksim::detector::fusion {

TextureSensor::TextureSensor(const std::vector<cv::Mat>& templates_rgb, double reference_distance)
    : templates_(templates_rgb), reference_distance_(reference_distance) {
  SEEKSIM_THROW_UNLESS(!templates_.empty(), "TextureSensor: no templates");
  SEEKSIM_THROW_UNLESS(std::isfinite(reference_distance) && reference_distance > 0,
                       "TextureSensor: template distance " << reference_distance << " must be positive");
}

TextureSensor::Prepared TextureSensor::Prepare(const cv::Mat& rgb, double distance) const {
  SEEKSIM_THROW_UNLESS(std::isfinite(distance) && distance > 0, "TextureSensor: distance " << distance << " must be positive");
  Prepared p;
  cv::Mat half;
  cv::pyrDown(rgb, half);
  const double scale = 0.5 * reference_distance_ / distance;
  for (const cv::Mat& t : templates_) {
    cv::Mat scaled;
    const cv::Size size(std::max(4, static_cast<int>(std::lround(t.cols * scale))),
                        std::max(4, static_cast<int>(std::lround(t.rows * scale))));
    if (size.width >= half.cols || size.height >= half.rows) continue;
    cv::resize(t, scaled, size, 0, 0, cv::INTER_AREA);
    cv::Mat response;
    cv::matchTemplate(half, scaled, response, cv::TM_SQDIFF_NORMED);
    p.responses.push_back(response);
    p.sizes.push_back(size);
  }
  return p;
}

double TextureSensor::Score(const Prepared& p, const ImageRegion& region) const {
  double best = 1.0;
  for (size_t i = 0; i < p.responses.size(); ++i) {
    // Template origins (half resolution) that put the template's centre inside the region.
    const cv::Size& s = p.sizes[i];
    const cv::Rect& b = region.bounds;
    const cv::Rect origins = cv::Rect(b.x / 2 - s.width / 2, b.y / 2 - s.height / 2, b.width / 2, b.height / 2) &
                             cv::Rect(0, 0, p.responses[i].cols, p.responses[i].rows);
    if (origins.area() <= 0) continue;
    cv::Mat mask = cv::Mat::zeros(origins.size(), CV_8UC1);
    std::vector<cv::Point> polygon;
    for (const cv::Point& q : region.polygon) {
      polygon.emplace_back(q.x / 2 - s.width / 2 - origins.x, q.y / 2 - s.height / 2 - origins.y);
    }
    cv::fillConvexPoly(mask, polygon, cv::Scalar(255));
    if (cv::countNonZero(mask) == 0) continue;
    double lo = 1, hi = 1;
    cv::minMaxLoc(p.responses[i](origins), &lo, &hi, nullptr, nullptr, mask);
    best = std::min(best, lo);
  }
  return std::clamp(1.0 - best, 0.0, 1.0);
}

}  // namespace seeksim::detector::fusion
