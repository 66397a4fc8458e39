#include "detector/fusion/paper_background.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "sim/check.h"

namespace seeksim::detector::fusion {
namespace {
constexpr int kRgbBins = 32;
constexpr int kRgbShift = 3;  // 256 / 32
}  // namespace

void PaperBackgroundOptions::Validate() const {
  SEEKSIM_THROW_UNLESS(components >= 1 && components <= 64, "paper background: components " << components << " must be in [1, 64]");
  SEEKSIM_THROW_UNLESS(samples_per_image >= 1 && samples_per_image <= 1000000,
                       "paper background: samples_per_image " << samples_per_image << " must be in [1, 1000000]");
  SEEKSIM_THROW_UNLESS(variance_floor >= 0 && std::isfinite(variance_floor), "paper background: variance_floor " << variance_floor << " must be >= 0");
  SEEKSIM_THROW_UNLESS(quantile > 0 && quantile < 0.5, "paper background: quantile " << quantile << " must be in (0, 0.5)");
  SEEKSIM_THROW_UNLESS(open_px >= 0 && close_px >= 0, "paper background: the morphology kernels must be >= 0");
}

PaperBackground PaperBackground::Train(const std::vector<cv::Mat>& rgb, const PaperBackgroundOptions& o) {
  o.Validate();
  SEEKSIM_THROW_UNLESS(!rgb.empty(), "paper background: no image of the empty workspace");
  std::mt19937 rng(o.seed);
  cv::Mat samples(static_cast<int>(rgb.size()) * o.samples_per_image, 3, CV_64F);
  int row = 0;
  for (const cv::Mat& image : rgb) {
    SEEKSIM_THROW_UNLESS(!image.empty() && image.type() == CV_8UC3, "paper background: an empty or non-RGB image");
    std::uniform_int_distribution<int> v(0, image.rows - 1), u(0, image.cols - 1);
    for (int i = 0; i < o.samples_per_image; ++i, ++row) {
      const cv::Vec3b p = image.at<cv::Vec3b>(v(rng), u(rng));
      for (int k = 0; k < 3; ++k) samples.at<double>(row, k) = p[k];
    }
  }
  PaperBackground b;
  b.mixture_ = GaussianMixture::Fit(samples, o.components, o.seed, o.variance_floor);
  b.open_px_ = o.open_px;
  b.close_px_ = o.close_px;
  // The fixed threshold: the density below which `quantile` of the workspace's own pixels fall.
  std::vector<double> densities(samples.rows);
  for (int i = 0; i < samples.rows; ++i) {
    densities[i] = b.mixture_.LogDensity(cv::Vec3d(samples.at<double>(i, 0), samples.at<double>(i, 1), samples.at<double>(i, 2)));
  }
  const size_t k = static_cast<size_t>(o.quantile * (densities.size() - 1));
  std::nth_element(densities.begin(), densities.begin() + k, densities.end());
  b.log_threshold_ = densities[k];
  b.table_.resize(kRgbBins * kRgbBins * kRgbBins);
  const double half = (1 << kRgbShift) / 2.0;
  for (int r = 0; r < kRgbBins; ++r)
    for (int g = 0; g < kRgbBins; ++g)
      for (int bl = 0; bl < kRgbBins; ++bl)
        b.table_[(r * kRgbBins + g) * kRgbBins + bl] =
            static_cast<float>(b.mixture_.LogDensity(cv::Vec3d((r << kRgbShift) + half, (g << kRgbShift) + half, (bl << kRgbShift) + half)));
  return b;
}

cv::Mat PaperBackground::Foreground(const cv::Mat& rgb) const {
  SEEKSIM_THROW_UNLESS(!rgb.empty() && rgb.type() == CV_8UC3, "paper background: an empty or non-RGB image");
  cv::Mat mask(rgb.size(), CV_8UC1);
  const float threshold = static_cast<float>(log_threshold_);
  for (int r = 0; r < rgb.rows; ++r) {
    const cv::Vec3b* px = rgb.ptr<cv::Vec3b>(r);
    unsigned char* m = mask.ptr<unsigned char>(r);
    for (int c = 0; c < rgb.cols; ++c) {
      const int index = ((px[c][0] >> kRgbShift) * kRgbBins + (px[c][1] >> kRgbShift)) * kRgbBins + (px[c][2] >> kRgbShift);
      m[c] = table_[index] < threshold ? 255 : 0;
    }
  }
  if (open_px_ > 1) cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {open_px_, open_px_}));
  if (close_px_ > 1) cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {close_px_, close_px_}));
  return mask;
}

}  // namespace seeksim::detector::fusion
