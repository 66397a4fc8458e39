#include "detector/fusion/texture_sensor.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"

namespace seeksim::detector::fusion {

cv::Mat RectifyFace(const cv::Mat& image, const std::array<cv::Point2d, 4>& c, cv::Size face) {
  const std::vector<cv::Point2f> from = {c[0], c[1], c[2], c[3]};
  const float w = static_cast<float>(face.width - 1), h = static_cast<float>(face.height - 1);
  const std::vector<cv::Point2f> to = {{0, 0}, {w, 0}, {w, h}, {0, h}};
  cv::Mat rectified;
  cv::warpPerspective(image, rectified, cv::getPerspectiveTransform(from, to), face, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return rectified;
}

TextureSensor::TextureSensor(const std::vector<cv::Mat>& faces_grey, const TextureOptions& options) : options_(options) {
  SEEKSIM_THROW_UNLESS(!faces_grey.empty(), "TextureSensor: no templates");
  face_ = faces_grey.front().size();
  SEEKSIM_THROW_UNLESS(face_.width > 4 * options_.slack_px && face_.height > 4 * options_.slack_px,
                       "TextureSensor: template face " << face_.width << " x " << face_.height << " is too small");
  for (const cv::Mat& f : faces_grey) {
    SEEKSIM_THROW_UNLESS(f.type() == CV_8UC1 && f.size() == face_, "TextureSensor: the templates must be grey faces of one size");
    cv::Mat turned;
    cv::flip(f, turned, -1);
    faces_.push_back(f);
    faces_.push_back(turned);
  }
}

namespace {
cv::Mat HighPass(const cv::Mat& grey, double sigma) {
  cv::Mat f, low;
  grey.convertTo(f, CV_32F);
  cv::GaussianBlur(f, low, cv::Size(), sigma);
  return f - low;
}
}  // namespace

double TextureSensor::Score(const cv::Mat& grey, const std::array<cv::Point2d, 4>& corners_px) const {
  SEEKSIM_THROW_UNLESS(!grey.empty() && grey.type() == CV_8UC1, "TextureSensor: the image is empty or not grey");
  const cv::Mat observed = HighPass(RectifyFace(grey, corners_px, face_), options_.highpass_sigma_px);
  // The camera saw the face's long side over this many pixels: blur the templates to match.
  const cv::Point2d side = corners_px[1] - corners_px[0];
  const double seen = std::min(1.0, std::hypot(side.x, side.y) / face_.width);
  const int s = options_.slack_px;
  const cv::Rect inner(s, s, face_.width - 2 * s, face_.height - 2 * s);
  double best = 0;
  for (const cv::Mat& f : faces_) {
    cv::Mat t = f;  // the template itself, or a blurred copy (never written into: it is shared)
    if (seen < 0.95) {
      cv::Mat small, blurred;
      cv::resize(f, small, cv::Size(), std::max(seen, 0.05), std::max(seen, 0.05), cv::INTER_AREA);
      cv::resize(small, blurred, face_, 0, 0, cv::INTER_LINEAR);
      t = blurred;
    }
    cv::Mat response;
    const cv::Mat high = HighPass(t, options_.highpass_sigma_px);
    cv::matchTemplate(observed, high(inner), response, cv::TM_CCOEFF_NORMED);
    double lo = 0, hi = 0;
    cv::minMaxLoc(response, &lo, &hi);
    if (std::isfinite(hi)) best = std::max(best, hi);
  }
  return std::clamp(best, 0.0, 1.0);
}

}  // namespace seeksim::detector::fusion
