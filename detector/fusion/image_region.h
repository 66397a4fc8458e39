#pragma once
// A convex polygon of an image (a workspace region's footprint, which a
// rolled camera sees rotated) with its clipped bounding box.

#include <opencv2/core.hpp>
#include <vector>

namespace seeksim::detector::fusion {

struct ImageRegion {
  std::vector<cv::Point> polygon;  // convex, image pixels
  cv::Rect bounds;                 // bounding box clipped to the image
  // Where an object must stand to belong to the region (convex, image pixels): the footprint grown
  // by a tolerance, so that one whose position is known to a centimetre or two, on the region's
  // edge, belongs to it and to its neighbour rather than to neither. Empty: the polygon.
  std::vector<cv::Point> catchment;

  // The whole image.
  static ImageRegion Whole(cv::Size size);
  // The polygon clipped to an image of `size` through its bounds.
  static ImageRegion FromPolygon(std::vector<cv::Point> polygon, cv::Size size);
  bool empty() const { return bounds.area() <= 0; }
  bool Contains(cv::Point2f p) const;
  // Whether an object standing at p (image pixels) belongs to the region.
  bool Catches(cv::Point2f p) const;
  // 255 inside the polygon, within `bounds` (a bounds-sized mask).
  cv::Mat MaskInBounds() const;
};

}  // namespace seeksim::detector::fusion
