#include "detector/fusion/image_region.h"

#include <opencv2/imgproc.hpp>

namespace seeksim::detector::fusion {

ImageRegion ImageRegion::Whole(cv::Size size) {
  return FromPolygon({{0, 0}, {size.width - 1, 0}, {size.width - 1, size.height - 1}, {0, size.height - 1}}, size);
}

ImageRegion ImageRegion::FromPolygon(std::vector<cv::Point> polygon, cv::Size size) {
  ImageRegion r;
  r.polygon = std::move(polygon);
  if (!r.polygon.empty()) r.bounds = cv::boundingRect(r.polygon) & cv::Rect(0, 0, size.width, size.height);
  return r;
}

bool ImageRegion::Contains(cv::Point2f p) const {
  return !polygon.empty() && bounds.contains(cv::Point(static_cast<int>(p.x), static_cast<int>(p.y))) &&
         cv::pointPolygonTest(polygon, p, false) >= 0;
}

bool ImageRegion::Catches(cv::Point2f p) const {
  if (catchment.empty()) return Contains(p);
  return !empty() && cv::pointPolygonTest(catchment, p, false) >= 0;
}

cv::Mat ImageRegion::MaskInBounds() const {
  cv::Mat mask = cv::Mat::zeros(bounds.size(), CV_8UC1);
  if (empty()) return mask;
  std::vector<cv::Point> shifted;
  for (const cv::Point& p : polygon) shifted.emplace_back(p.x - bounds.x, p.y - bounds.y);
  cv::fillConvexPoly(mask, shifted, cv::Scalar(255));
  return mask;
}

}  // namespace seeksim::detector::fusion
