#pragma once
// A value for every 8-bit 3-channel colour, tabulated once on a 32^3 grid
// (8 levels a bin, the value at each bin's centre), so that a frame costs one
// look-up a pixel; and the mask of the pixels whose value crosses a
// threshold, cleaned by morphology. What both background models share.

#include <functional>
#include <opencv2/core.hpp>
#include <vector>

namespace seeksim::detector::fusion {

class ColourTable {
 public:
  ColourTable() = default;
  // f(channel 0, channel 1, channel 2) at each bin's centre.
  explicit ColourTable(const std::function<double(double, double, double)>& f);
  // 255 where a pixel's value is above `threshold` (`above`) or below it, then an opening of
  // `open_px` and a closing of `close_px` (none at 0 or 1).
  cv::Mat Mask(const cv::Mat& image, float threshold, bool above, int open_px, int close_px) const;

 private:
  std::vector<float> values_;
};

}  // namespace seeksim::detector::fusion
