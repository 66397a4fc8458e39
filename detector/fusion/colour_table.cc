#include "detector/fusion/colour_table.h"

#include <opencv2/imgproc.hpp>

#include "sim/check.h"

namespace seeksim::detector::fusion {
namespace {
constexpr int kTableBins = 32;
constexpr int kTableShift = 3;  // 256 / 32
}  // namespace

ColourTable::ColourTable(const std::function<double(double, double, double)>& f) : values_(kTableBins * kTableBins * kTableBins) {
  const double half = (1 << kTableShift) / 2.0;
  for (int a = 0; a < kTableBins; ++a)
    for (int b = 0; b < kTableBins; ++b)
      for (int c = 0; c < kTableBins; ++c)
        values_[(a * kTableBins + b) * kTableBins + c] =
            static_cast<float>(f((a << kTableShift) + half, (b << kTableShift) + half, (c << kTableShift) + half));
}

cv::Mat ColourTable::Mask(const cv::Mat& image, float threshold, bool above, int open_px, int close_px) const {
  SEEKSIM_THROW_UNLESS(!image.empty() && image.type() == CV_8UC3, "ColourTable: an empty or non-3-channel 8-bit image");
  SEEKSIM_THROW_UNLESS(!values_.empty(), "ColourTable: not filled");
  cv::Mat mask(image.size(), CV_8UC1);
  for (int r = 0; r < image.rows; ++r) {
    const cv::Vec3b* px = image.ptr<cv::Vec3b>(r);
    unsigned char* m = mask.ptr<unsigned char>(r);
    for (int c = 0; c < image.cols; ++c) {
      const float v = values_[((px[c][0] >> kTableShift) * kTableBins + (px[c][1] >> kTableShift)) * kTableBins + (px[c][2] >> kTableShift)];
      m[c] = (above ? v > threshold : v < threshold) ? 255 : 0;
    }
  }
  if (open_px > 1) cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {open_px, open_px}));
  if (close_px > 1) cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {close_px, close_px}));
  return mask;
}

}  // namespace seeksim::detector::fusion
