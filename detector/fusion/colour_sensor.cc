#include "detector/fusion/colour_sensor.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"
#include "sim/json_fields.h"

namespace seeksim::detector::fusion {

nlohmann::json HsvBounds::ToJson() const {
  return {{"lower_hsv", {lower[0], lower[1], lower[2]}}, {"upper_hsv", {upper[0], upper[1], upper[2]}}};
}

HsvBounds HsvBounds::FromJson(const nlohmann::json& j, const std::string& source) {
  const std::string where = source + ": colour";
  json::CheckKeys(j, {"lower_hsv", "upper_hsv"}, where);
  HsvBounds b;
  // OpenCV's 8-bit HSV: hue in [0, 180], saturation and value in [0, 255].
  const double top[3] = {180, 255, 255};
  for (const auto& [field, target] : {std::pair<const char*, cv::Scalar*>{"lower_hsv", &b.lower}, {"upper_hsv", &b.upper}}) {
    const nlohmann::json& v = json::Array(j, field, 3, where);
    for (int c = 0; c < 3; ++c) {
      (*target)[c] = json::NumberIn(v[c], 0, top[c], where + ": field '" + field + "[" + std::to_string(c) + "]'");
    }
  }
  for (int c = 0; c < 3; ++c) {
    SEEKSIM_THROW_UNLESS(b.lower[c] <= b.upper[c], where << ": field 'lower_hsv[" << c << "]' = " << b.lower[c]
                                                         << " exceeds upper_hsv[" << c << "] = " << b.upper[c]);
  }
  return b;
}

HsvBounds LearnHsvBounds(const std::vector<cv::Mat>& rgb, const std::vector<cv::Mat>& masks,
                         const ColourLearnOptions& o) {
  SEEKSIM_THROW_UNLESS(rgb.size() == masks.size(), "LearnHsvBounds: " << rgb.size() << " images but "
                                                                      << masks.size() << " masks");
  std::vector<double> channel[3];
  for (size_t i = 0; i < rgb.size(); ++i) {
    cv::Mat hsv;
    cv::cvtColor(rgb[i], hsv, cv::COLOR_RGB2HSV);
    for (int r = 0; r < hsv.rows; ++r) {
      const cv::Vec3b* px = hsv.ptr<cv::Vec3b>(r);
      const unsigned char* m = masks[i].ptr<unsigned char>(r);
      for (int c = 0; c < hsv.cols; ++c) {
        if (!m[c]) continue;
        for (int k = 0; k < 3; ++k) channel[k].push_back(px[c][k]);
      }
    }
  }
  SEEKSIM_THROW_UNLESS(!channel[0].empty(), "LearnHsvBounds: the masks select no pixel");
  HsvBounds b;
  const double max[3] = {180, 255, 255};
  for (int k = 0; k < 3; ++k) {
    std::vector<double>& v = channel[k];
    std::sort(v.begin(), v.end());
    const auto at = [&](double p) { return v[std::min(v.size() - 1, static_cast<size_t>(p / 100.0 * v.size()))]; };
    b.lower[k] = std::max(0.0, at(o.low_percentile) - o.margin);
    b.upper[k] = std::min(max[k], at(o.high_percentile) + o.margin);
  }
  return b;
}

cv::Mat ColourMask(const cv::Mat& rgb, const HsvBounds& bounds) {
  SEEKSIM_THROW_UNLESS(!rgb.empty() && rgb.type() == CV_8UC3, "ColourMask: image is empty or not 8-bit RGB");
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  return ColourMaskOfHsv(hsv, bounds);
}

cv::Mat ColourMaskOfHsv(const cv::Mat& hsv, const HsvBounds& bounds) {
  SEEKSIM_THROW_UNLESS(!hsv.empty() && hsv.type() == CV_8UC3, "ColourMask: image is empty or not 8-bit HSV");
  cv::Mat mask;
  cv::inRange(hsv, bounds.lower, bounds.upper, mask);
  return mask;
}

}  // namespace seeksim::detector::fusion
