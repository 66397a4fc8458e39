#include "detector/fusion/paper_texture.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"

namespace seeksim::detector::fusion {

PaperTextureSensor::PaperTextureSensor(const std::vector<cv::Mat>& faces_grey) : faces_(faces_grey) {
  SEEKSIM_THROW_UNLESS(!faces_.empty(), "paper texture: no template face");
  for (const cv::Mat& f : faces_) {
    SEEKSIM_THROW_UNLESS(!f.empty() && f.type() == CV_8UC1, "paper texture: a template face must be a non-empty grey image");
  }
}

double PaperTextureSensor::Score(const cv::Mat& grey, const cv::Rect& region, cv::Size face_px) const {
  SEEKSIM_THROW_UNLESS(!grey.empty() && grey.type() == CV_8UC1, "paper texture: the image must be a non-empty grey image");
  SEEKSIM_THROW_UNLESS(face_px.width > 0 && face_px.height > 0, "paper texture: the face's size " << face_px << " must be positive");
  const cv::Rect image(cv::Point(), grey.size());
  double best = 0;
  for (const cv::Mat& face : faces_) {
    // The template's long side along the face's long side, at the face's size in the image.
    const bool wide = face.cols >= face.rows;
    const int longer = std::max(face_px.width, face_px.height), shorter = std::min(face_px.width, face_px.height);
    const cv::Size size = wide ? cv::Size(longer, shorter) : cv::Size(shorter, longer);
    if (size.width > grey.cols || size.height > grey.rows) continue;
    cv::Mat scaled;
    cv::resize(face, scaled, size, 0, 0, cv::INTER_AREA);
    cv::Rect search = region & image;
    if (search.empty()) search = cv::Rect(region.x + region.width / 2, region.y + region.height / 2, 1, 1) & image;
    if (search.empty()) continue;
    // Grown about its centre until it holds the template, then kept inside the image.
    const int w = std::max(search.width, size.width), h = std::max(search.height, size.height);
    cv::Rect grown(search.x + search.width / 2 - w / 2, search.y + search.height / 2 - h / 2, w, h);
    grown.x = std::clamp(grown.x, 0, grey.cols - w);
    grown.y = std::clamp(grown.y, 0, grey.rows - h);
    cv::Mat sqdiff;
    cv::matchTemplate(grey(grown), scaled, sqdiff, cv::TM_SQDIFF);
    double lowest = 0, highest = 0;
    cv::minMaxLoc(sqdiff, &lowest, &highest);
    const double rms = std::sqrt(std::max(0.0, lowest) / size.area());
    best = std::max(best, 1.0 - rms / 255.0);
  }
  return best;
}

}  // namespace seeksim::detector::fusion
