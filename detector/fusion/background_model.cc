#include "detector/fusion/background_model.h"

#include "detector/fusion/gaussian_mixture.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "sim/check.h"
#include "sim/json_fields.h"

namespace seeksim::detector::fusion {
namespace {
// An OpenCV HSV colour (h in [0, 180)) as a point of the HSV cone: (s cos h, s sin h, v). Hue is an
// angle, and it means less the greyer the colour: the noise of a grey floor swings its hue
// widely (and across 0 for a brownish one) but moves it little here.
cv::Vec3d Cone(double h, double s, double v) {
  const double a = h * M_PI / 90;
  return {s * std::cos(a), s * std::sin(a), v};
}
}  // namespace

BackgroundModel BackgroundModel::Train(const std::vector<cv::Mat>& rgb, const BackgroundOptions& o) {
  SEEKSIM_THROW_UNLESS(!rgb.empty(), "BackgroundModel::Train: no background images");
  SEEKSIM_THROW_UNLESS(o.components > 0 && o.samples_per_image > 0, "BackgroundModel::Train: bad options");
  std::mt19937 rng(o.seed);
  cv::Mat samples(0, 3, CV_64F);
  for (const cv::Mat& rgb_image : rgb) {
    SEEKSIM_THROW_UNLESS(!rgb_image.empty() && rgb_image.type() == CV_8UC3, "BackgroundModel::Train: empty or non-RGB image");
    cv::Mat image;
    cv::cvtColor(rgb_image, image, cv::COLOR_RGB2HSV);
    std::uniform_int_distribution<int> row(0, image.rows - 1), col(0, image.cols - 1);
    for (int i = 0; i < o.samples_per_image; ++i) {
      const cv::Vec3b p = image.at<cv::Vec3b>(row(rng), col(rng));
      const cv::Vec3d c = Cone(p[0], p[1], p[2]);
      const double s[3] = {c[0], c[1], c[2]};
      samples.push_back(cv::Mat(1, 3, CV_64F, const_cast<double*>(s)).clone());
    }
  }
  // Rendered backgrounds have few distinct colours, so EM components collapse;
  // a variance floor of (variance_floor)^2 stands for sensor colour noise.
  BackgroundModel model;
  model.mixture_ = GaussianMixture::Fit(samples, o.components, o.seed, o.variance_floor);
  model.open_px_ = o.open_px;
  model.close_px_ = o.close_px;
  model.threshold_ = o.threshold_sigma;
  model.BuildTable();
  return model;
}

double BackgroundModel::Distance(const cv::Vec3d& x) const {
  // Mahalanobis distance to the nearest component (of weight >= 1%): a colour
  // that no component explains within `threshold` sigmas has a background
  // density (equation 4) below that component's density at that distance.
  double best = INFINITY;
  for (size_t k = 0; k < mixture_.components().size(); ++k) {
    if (mixture_.components()[k].weight < 0.01) continue;
    best = std::min(best, mixture_.Mahalanobis(k, x));
  }
  return best;
}

void BackgroundModel::BuildTable() {
  table_ = ColourTable([this](double h, double s, double v) { return Distance(Cone(h, s, v)); });
}

cv::Mat BackgroundModel::Foreground(const cv::Mat& rgb_image) const {
  SEEKSIM_THROW_UNLESS(!rgb_image.empty() && rgb_image.type() == CV_8UC3, "BackgroundModel::Foreground: empty or non-RGB image");
  cv::Mat hsv;
  cv::cvtColor(rgb_image, hsv, cv::COLOR_RGB2HSV);
  return ForegroundOfHsv(hsv);
}

cv::Mat BackgroundModel::ForegroundOfHsv(const cv::Mat& hsv) const {
  SEEKSIM_THROW_UNLESS(!hsv.empty() && hsv.type() == CV_8UC3, "BackgroundModel::Foreground: empty or non-HSV image");
  return table_.Mask(hsv, static_cast<float>(threshold_), true, open_px_, close_px_);
}

nlohmann::json BackgroundModel::ToJson() const {
  nlohmann::json j;
  j["threshold_sigma"] = threshold_;
  j["open_px"] = open_px_;
  j["close_px"] = close_px_;
  for (const GaussianMixture::Component& k : mixture_.components()) {
    nlohmann::json c = nlohmann::json::array();
    for (int i = 0; i < 9; ++i) c.push_back(k.covariance.val[i]);
    j["components"].push_back({{"weight", k.weight}, {"mean_cone", {k.mean[0], k.mean[1], k.mean[2]}}, {"covariance", c}});
  }
  return j;
}

BackgroundModel BackgroundModel::FromJson(const nlohmann::json& j, const std::string& source) {
  const std::string where = source + ": background";
  json::CheckKeys(j, {"threshold_sigma", "open_px", "close_px", "components"}, where);
  BackgroundModel m;
  m.threshold_ = json::NumberAbove(j, "threshold_sigma", 0, 1e3, where);
  m.open_px_ = j.contains("open_px") ? static_cast<int>(json::IntegerIn(j, "open_px", 0, 255, where)) : 3;
  m.close_px_ = j.contains("close_px") ? static_cast<int>(json::IntegerIn(j, "close_px", 0, 255, where)) : 5;
  const nlohmann::json& components = json::Array(j, "components", -1, where);
  SEEKSIM_THROW_UNLESS(!components.empty(), where << ": field 'components' is empty");
  double total_weight = 0;
  std::vector<GaussianMixture::Component> mixture;
  for (size_t k = 0; k < components.size(); ++k) {
    const std::string at = where + ".components[" + std::to_string(k) + "]";
    const nlohmann::json& c = components[k];
    json::CheckKeys(c, {"weight", "mean_cone", "covariance"}, at);
    const double weight = json::NumberAbove(c, "weight", 0, 1, at);
    total_weight += weight;
    const nlohmann::json& mean = json::Array(c, "mean_cone", 3, at);
    const nlohmann::json& covariance = json::Array(c, "covariance", 9, at);
    cv::Matx33d cov;
    for (int i = 0; i < 9; ++i) cov.val[i] = json::NumberIn(covariance[i], -1e9, 1e9, at + ": field 'covariance[" + std::to_string(i) + "]'");
    SEEKSIM_THROW_UNLESS(cv::norm(cov - cov.t()) <= 1e-6 * std::max(1.0, cv::norm(cov)), at << ": field 'covariance' is not symmetric");
    cv::Matx31d eigenvalues;
    cv::eigen(cov, eigenvalues);
    SEEKSIM_THROW_UNLESS(eigenvalues(2) > 0, at << ": field 'covariance' is not positive definite (smallest eigenvalue " << eigenvalues(2) << ")");
    GaussianMixture::Component component;
    component.weight = weight;
    component.mean = cv::Vec3d(json::NumberIn(mean[0], -255, 255, at + ": field 'mean_cone[0]'"),
                               json::NumberIn(mean[1], -255, 255, at + ": field 'mean_cone[1]'"),
                               json::NumberIn(mean[2], 0, 255, at + ": field 'mean_cone[2]'"));
    component.covariance = cov;
    mixture.push_back(component);
  }
  SEEKSIM_THROW_UNLESS(std::abs(total_weight - 1) <= 1e-3, where << ": the components' weights sum to " << total_weight << ", not 1");
  m.mixture_ = GaussianMixture(std::move(mixture));
  m.BuildTable();
  return m;
}

}  // namespace seeksim::detector::fusion
