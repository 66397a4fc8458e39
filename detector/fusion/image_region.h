#pragma once
// A convex polygon of an image (a workspace region's footprint, which a
// rolled camera sees rotated) with its clipped bounding box.

#include <opencv2/core.hpp>
#include <vector>

namespace seeksim::detector::fusion {

struct ImageRegion {
  std::vector<cv::Point> polygon;  // convex, image pixels
  cv::Rect bounds;                 // bounding box clipped to the image

  // The whole image.
  static ImageRegion Whole(cv::Size size);
  // The polygon clipped to an image of `size` through its bounds.
  static ImageRegion FromPolygon(std::vector<cv::Point> polygon, cv::Size size);
  bool empty() const { return bounds.area() <= 0; }
  bool Contains(cv::Point2f p) const;
  // 255 inside the polygon, within `bounds` (a bounds-sized mask).
  cv::Mat MaskInBounds() const;
};

}  // namespace seeksim::detector::fusion
