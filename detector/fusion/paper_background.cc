#include "detector/fusion/paper_background.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "sim/check.h"
#include "sim/json_fields.h"

namespace seeksim::detector::fusion {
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
  b.BuildTable();
  return b;
}

void PaperBackground::BuildTable() {
  table_ = ColourTable([this](double r, double g, double b) { return mixture_.LogDensity(cv::Vec3d(r, g, b)); });
}

nlohmann::json PaperBackground::ToJson() const {
  return {{"log_threshold", log_threshold_}, {"open_px", open_px_}, {"close_px", close_px_}, {"components", mixture_.ToJson("mean_rgb")}};
}

PaperBackground PaperBackground::FromJson(const nlohmann::json& j, const std::string& source) {
  const std::string where = source + ": background";
  json::CheckKeys(j, {"log_threshold", "open_px", "close_px", "components"}, where);
  PaperBackground b;
  b.log_threshold_ = json::NumberIn(j, "log_threshold", -1e4, 1e4, where);
  b.open_px_ = static_cast<int>(json::IntegerIn(j, "open_px", 0, 255, where));
  b.close_px_ = static_cast<int>(json::IntegerIn(j, "close_px", 0, 255, where));
  b.mixture_ = GaussianMixture::FromJson(json::Array(j, "components", -1, where), "mean_rgb", cv::Vec3d(0, 0, 0),
                                         cv::Vec3d(255, 255, 255), where);
  b.BuildTable();
  return b;
}

cv::Mat PaperBackground::Foreground(const cv::Mat& rgb) const {
  SEEKSIM_THROW_UNLESS(!rgb.empty() && rgb.type() == CV_8UC3, "paper background: an empty or non-RGB image");
  return table_.Mask(rgb, static_cast<float>(log_threshold_), false, open_px_, close_px_);
}

}  // namespace seeksim::detector::fusion
