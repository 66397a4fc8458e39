#include "detector/fusion/texture_sensor.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"

namespace seeksim::detector::fusion {

namespace {
// The homography from the image's quadrilateral `c` onto a `face`-sized image.
cv::Mat FaceHomography(const std::array<cv::Point2d, 4>& c, cv::Size face) {
  const std::vector<cv::Point2f> from = {c[0], c[1], c[2], c[3]};
  const float w = static_cast<float>(face.width - 1), h = static_cast<float>(face.height - 1);
  const std::vector<cv::Point2f> to = {{0, 0}, {w, 0}, {w, h}, {0, h}};
  return cv::getPerspectiveTransform(from, to);
}
}  // namespace

cv::Mat RectifyFace(const cv::Mat& image, const std::array<cv::Point2d, 4>& c, cv::Size face) {
  cv::Mat rectified;
  cv::warpPerspective(image, rectified, FaceHomography(c, face), face, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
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

// The same over the pixels `mask` keeps alone (normalized convolution: the blur of the kept pixels
// over the blur of the mask), zero elsewhere, so an occluder's edge leaves no response.
cv::Mat MaskedHighPass(const cv::Mat& grey, const cv::Mat& mask, double sigma) {
  cv::Mat f, m, low, weight;
  grey.convertTo(f, CV_32F);
  mask.convertTo(m, CV_32F, 1.0 / 255);
  cv::GaussianBlur(f.mul(m), low, cv::Size(), sigma);
  cv::GaussianBlur(m, weight, cv::Size(), sigma);
  cv::Mat high = f - low / cv::max(weight, 1e-3);
  high.setTo(0, mask == 0);
  return high;
}
}  // namespace

std::optional<double> TextureSensor::Score(const cv::Mat& grey, const std::array<cv::Point2d, 4>& corners_px,
                                           const cv::Mat& visible) const {
  SEEKSIM_THROW_UNLESS(!grey.empty() && grey.type() == CV_8UC1, "TextureSensor: the image is empty or not grey");
  SEEKSIM_THROW_UNLESS(visible.empty() || (visible.type() == CV_8UC1 && visible.size() == grey.size()),
                       "TextureSensor: the visible mask must be 8-bit and the image's size");
  const int s = options_.slack_px;
  const cv::Rect inner(s, s, face_.width - 2 * s, face_.height - 2 * s);
  cv::Mat observed, shown;  // shown: the template pixels compared, whatever shift within the slack
  if (visible.empty()) {
    observed = HighPass(RectifyFace(grey, corners_px, face_), options_.highpass_sigma_px);
  } else {
    cv::Mat face_visible;
    cv::warpPerspective(visible, face_visible, FaceHomography(corners_px, face_), face_, cv::INTER_NEAREST,
                        cv::BORDER_CONSTANT, cv::Scalar(0));
    if (cv::countNonZero(face_visible) < options_.min_visible * face_.area()) return std::nullopt;
    observed = MaskedHighPass(RectifyFace(grey, corners_px, face_), face_visible, options_.highpass_sigma_px);
    cv::erode(face_visible, shown, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * s + 1, 2 * s + 1)));
    shown = shown(inner).clone();
    if (cv::countNonZero(shown) < options_.min_visible * inner.area()) return std::nullopt;
    if (cv::countNonZero(shown) == inner.area()) shown = cv::Mat();  // all of it: the plain correlation
  }
  // The camera saw the face's long side over this many pixels: blur the templates to match.
  const cv::Point2d side = corners_px[1] - corners_px[0];
  const double seen = std::min(1.0, std::hypot(side.x, side.y) / face_.width);
  // Each template is correlated on its own, on every core; the best is the same whatever the split.
  std::vector<double> scores(faces_.size(), 0.0);
  cv::parallel_for_(cv::Range(0, static_cast<int>(faces_.size())), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      const cv::Mat& f = faces_[i];
      cv::Mat t = f;  // the template itself, or a blurred copy (never written into: it is shared)
      if (seen < 0.95) {
        cv::Mat small, blurred;
        cv::resize(f, small, cv::Size(), std::max(seen, 0.05), std::max(seen, 0.05), cv::INTER_AREA);
        cv::resize(small, blurred, face_, 0, 0, cv::INTER_LINEAR);
        t = blurred;
      }
      cv::Mat response;
      const cv::Mat high = HighPass(t, options_.highpass_sigma_px);
      if (shown.empty()) cv::matchTemplate(observed, high(inner), response, cv::TM_CCOEFF_NORMED);
      else cv::matchTemplate(observed, high(inner), response, cv::TM_CCOEFF_NORMED, shown);
      double lo = 0, hi = 0;
      cv::minMaxLoc(response, &lo, &hi);
      if (std::isfinite(hi)) scores[i] = hi;
    }
  });
  return std::clamp(*std::max_element(scores.begin(), scores.end()), 0.0, 1.0);
}

}  // namespace seeksim::detector::fusion
