#include "detector/fusion/paper_texture.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"

namespace seeksim::detector::fusion {

PaperTextureSensor::PaperTextureSensor(const std::vector<cv::Mat>& faces) : faces_(faces) {
  SEEKSIM_THROW_UNLESS(!faces_.empty(), "paper texture: no template face");
  const int type = faces_.front().type();
  SEEKSIM_THROW_UNLESS(type == CV_8UC1 || type == CV_8UC3, "paper texture: a template face must be an 8-bit grey or colour image");
  for (const cv::Mat& f : faces_) {
    SEEKSIM_THROW_UNLESS(!f.empty() && f.type() == type, "paper texture: the template faces must be non-empty images of one type");
  }
}

double PaperTextureSensor::Score(const cv::Mat& image, const cv::RotatedRect& face) const {
  SEEKSIM_THROW_UNLESS(!image.empty() && image.type() == faces_.front().type(),
                       "paper texture: the image must be non-empty and of the templates' type (" << faces_.front().channels()
                                                                                                   << " channels)");
  SEEKSIM_THROW_UNLESS(std::isfinite(face.center.x) && std::isfinite(face.center.y) && std::isfinite(face.size.width) &&
                           std::isfinite(face.size.height) && std::isfinite(face.angle),
                       "paper texture: the face's rectangle must be finite");
  cv::Point2f k[4];
  face.points(k);
  const cv::Point2f along = cv::norm(k[1] - k[0]) >= cv::norm(k[2] - k[1]) ? k[1] - k[0] : k[2] - k[1];
  const int longer = cvRound(std::max(face.size.width, face.size.height)), shorter = cvRound(std::min(face.size.width, face.size.height));
  if (shorter < 2) return 0;
  // The region turned so that its long side runs along x, centred in a patch with the margin around it.
  const int margin = std::max(2, longer / 10);
  const cv::Size patch(longer + 2 * margin, shorter + 2 * margin);
  cv::Mat A = cv::getRotationMatrix2D(face.center, std::atan2(along.y, along.x) * 180 / M_PI, 1.0);
  A.at<double>(0, 2) += patch.width / 2.0 - face.center.x;
  A.at<double>(1, 2) += patch.height / 2.0 - face.center.y;
  cv::Mat upright;
  cv::warpAffine(image, upright, A, patch, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  double best = 0;
  for (const cv::Mat& f : faces_) {
    cv::Mat scaled;
    cv::resize(f.cols >= f.rows ? f : f.t(), scaled, cv::Size(longer, shorter), 0, 0, cv::INTER_AREA);
    for (int turn = 0; turn < 2; ++turn) {
      if (turn == 1) cv::rotate(scaled, scaled, cv::ROTATE_180);
      cv::Mat sqdiff;
      cv::matchTemplate(upright, scaled, sqdiff, cv::TM_SQDIFF);
      double lowest = 0, highest = 0;
      cv::minMaxLoc(sqdiff, &lowest, &highest);
      const double rms = std::sqrt(std::max(0.0, lowest) / (scaled.total() * scaled.channels()));
      best = std::max(best, 1.0 - rms / 255.0);
    }
  }
  return best;
}

}  // namespace seeksim::detector::fusion
