#include "detector/fusion/paper_colour.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/ml.hpp>
#include <random>

#include "sim/check.h"

namespace seeksim::detector::fusion {
namespace {

// Up to `capacity` items of a stream, each kept with equal chance (reservoir sampling).
class Reservoir {
 public:
  Reservoir(int capacity, std::mt19937_64& rng) : capacity_(capacity), rng_(rng) {}
  void Offer(const cv::Vec3f& x) {
    ++seen_;
    if (static_cast<int>(kept_.size()) < capacity_) {
      kept_.push_back(x);
      return;
    }
    const std::uint64_t j = std::uniform_int_distribution<std::uint64_t>(0, seen_ - 1)(rng_);
    if (j < static_cast<std::uint64_t>(capacity_)) kept_[j] = x;
  }
  const std::vector<cv::Vec3f>& kept() const { return kept_; }
  std::uint64_t seen() const { return seen_; }

 private:
  int capacity_;
  std::mt19937_64& rng_;
  std::uint64_t seen_ = 0;
  std::vector<cv::Vec3f> kept_;
};

const cv::Vec3f kScale(1.0f / 180, 1.0f / 255, 1.0f / 255);  // OpenCV's 8-bit HSV to [0, 1]

double Percentile(std::vector<float> values, double percent) {
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(std::floor(percent / 100 * (values.size() - 1) + 0.5)));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

}  // namespace

void PaperColourOptions::Validate() const {
  SEEKSIM_THROW_UNLESS(samples_per_class >= 10 && samples_per_class <= 100000,
                       "paper colour: samples_per_class " << samples_per_class << " must be in [10, 100000]");
  SEEKSIM_THROW_UNLESS(c > 0 && std::isfinite(c) && gamma > 0 && std::isfinite(gamma),
                       "paper colour: the SVM's C " << c << " and gamma " << gamma << " must be positive");
  SEEKSIM_THROW_UNLESS(low_percentile >= 0 && low_percentile < high_percentile && high_percentile <= 100,
                       "paper colour: percentiles " << low_percentile << " and " << high_percentile << " must satisfy 0 <= low < high <= 100");
}

PaperColourModel LearnPaperColour(const std::vector<cv::Mat>& rgb, const std::vector<cv::Mat>& masks, std::uint64_t seed,
                                  const PaperColourOptions& o) {
  o.Validate();
  SEEKSIM_THROW_UNLESS(!rgb.empty() && rgb.size() == masks.size(),
                       "paper colour: " << rgb.size() << " images and " << masks.size() << " masks (one mask an image, at least one)");
  std::mt19937_64 rng(seed);
  Reservoir target(o.samples_per_class, rng), background(o.samples_per_class, rng);
  for (size_t i = 0; i < rgb.size(); ++i) {
    SEEKSIM_THROW_UNLESS(rgb[i].type() == CV_8UC3 && masks[i].type() == CV_8UC1 && rgb[i].size() == masks[i].size(),
                         "paper colour: image " << i << " must be 8-bit RGB with an 8-bit mask of its size");
    cv::Mat hsv;
    cv::cvtColor(rgb[i], hsv, cv::COLOR_RGB2HSV);
    for (int r = 0; r < hsv.rows; ++r) {
      const cv::Vec3b* h = hsv.ptr<cv::Vec3b>(r);
      const unsigned char* m = masks[i].ptr<unsigned char>(r);
      for (int c = 0; c < hsv.cols; ++c) (m[c] ? target : background).Offer(cv::Vec3f(h[c][0], h[c][1], h[c][2]));
    }
  }
  SEEKSIM_THROW_UNLESS(target.seen() > 0, "paper colour: the masks mark no target pixel");
  SEEKSIM_THROW_UNLESS(background.seen() > 0, "paper colour: the masks leave no background pixel");
  const int n = static_cast<int>(target.kept().size() + background.kept().size());
  cv::Mat samples(n, 3, CV_32F), labels(n, 1, CV_32S);
  int row = 0;
  for (const auto* set : {&target.kept(), &background.kept()}) {
    for (const cv::Vec3f& x : *set) {
      for (int k = 0; k < 3; ++k) samples.at<float>(row, k) = x[k] * kScale[k];
      labels.at<int>(row) = set == &target.kept() ? 1 : -1;
      ++row;
    }
  }
  cv::Ptr<cv::ml::SVM> svm = cv::ml::SVM::create();
  svm->setType(cv::ml::SVM::C_SVC);
  svm->setKernel(cv::ml::SVM::RBF);
  svm->setC(o.c);
  svm->setGamma(o.gamma);
  svm->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 10000, 1e-6));
  svm->train(samples, cv::ml::ROW_SAMPLE, labels);
  cv::Mat predicted;
  svm->predict(samples, predicted);
  PaperColourModel model;
  model.support_vectors = svm->getSupportVectors().rows;
  std::vector<float> channel[3];
  int right = 0;
  for (int i = 0; i < n; ++i) {
    const int label = predicted.at<float>(i) > 0 ? 1 : -1;
    right += label == labels.at<int>(i);
    if (labels.at<int>(i) == 1 && label == 1) {
      for (int k = 0; k < 3; ++k) channel[k].push_back(samples.at<float>(i, k) / kScale[k]);
    }
  }
  model.training_accuracy = static_cast<double>(right) / n;
  model.accepted_fraction = static_cast<double>(channel[0].size()) / target.kept().size();
  SEEKSIM_THROW_UNLESS(!channel[0].empty(), "paper colour: the SVM accepts none of the target's " << target.kept().size() << " pixels");
  const double top[3] = {180, 255, 255};
  for (int k = 0; k < 3; ++k) {
    model.bounds.lower[k] = std::max(0.0, std::floor(Percentile(channel[k], o.low_percentile)));
    model.bounds.upper[k] = std::min(top[k], std::ceil(Percentile(channel[k], o.high_percentile)));
  }
  return model;
}

}  // namespace seeksim::detector::fusion
