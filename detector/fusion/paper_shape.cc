#include "detector/fusion/paper_shape.h"

#include <algorithm>
#include <cmath>

#include "sim/check.h"

namespace seeksim::detector::fusion {

void PaperShapeOptions::Validate() const {
  SEEKSIM_THROW_UNLESS(features >= 10 && features <= 100000, "paper shape: features " << features << " must be in [10, 100000]");
  SEEKSIM_THROW_UNLESS(good_distance > 0 && std::isfinite(good_distance), "paper shape: good_distance " << good_distance << " must be positive");
  SEEKSIM_THROW_UNLESS(min_keypoints >= 1, "paper shape: min_keypoints " << min_keypoints << " must be at least 1");
}

PaperShapeSensor::PaperShapeSensor(const std::vector<cv::Mat>& faces_grey, const PaperShapeOptions& o)
    : options_(o), sift_(cv::SIFT::create(o.features)) {
  o.Validate();
  SEEKSIM_THROW_UNLESS(!faces_grey.empty(), "paper shape: no template face");
  for (const cv::Mat& face : faces_grey) {
    SEEKSIM_THROW_UNLESS(!face.empty() && face.type() == CV_8UC1, "paper shape: a template face must be a non-empty grey image");
    std::vector<cv::KeyPoint> keypoints;
    cv::Mat descriptors;
    sift_->detectAndCompute(face, cv::Mat(), keypoints, descriptors);
    descriptors_.push_back(descriptors);
  }
}

double PaperShapeSensor::Score(const cv::Mat& grey, const cv::Rect& roi, const cv::Mat& mask) const {
  SEEKSIM_THROW_UNLESS(!grey.empty() && grey.type() == CV_8UC1, "paper shape: the image must be a non-empty grey image");
  const cv::Rect inside = roi & cv::Rect(cv::Point(), grey.size());
  if (inside.empty()) return 0;
  SEEKSIM_THROW_UNLESS(mask.empty() || (mask.size() == roi.size() && mask.type() == CV_8UC1),
                       "paper shape: the candidate's mask must be 8-bit and of its roi's size");
  const cv::Mat crop_mask = mask.empty() ? cv::Mat() : mask(inside - roi.tl()).clone();
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  sift_->detectAndCompute(grey(inside), crop_mask, keypoints, descriptors);
  if (static_cast<int>(keypoints.size()) < options_.min_keypoints) return 0;
  const cv::BFMatcher matcher(cv::NORM_L2);
  double best = 0;
  for (const cv::Mat& t : descriptors_) {
    if (t.empty()) continue;
    std::vector<cv::DMatch> matches;
    matcher.match(descriptors, t, matches);
    const auto good = std::count_if(matches.begin(), matches.end(), [&](const cv::DMatch& m) { return m.distance < options_.good_distance; });
    best = std::max(best, static_cast<double>(good) / keypoints.size());
  }
  return best;
}

}  // namespace seeksim::detector::fusion
