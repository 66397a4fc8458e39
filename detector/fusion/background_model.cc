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
  return {{"threshold_sigma", threshold_}, {"open_px", open_px_}, {"close_px", close_px_}, {"components", mixture_.ToJson("mean_cone")}};
}

BackgroundModel BackgroundModel::FromJson(const nlohmann::json& j, const std::string& source) {
  const std::string where = source + ": background";
  json::CheckKeys(j, {"threshold_sigma", "open_px", "close_px", "components"}, where);
  BackgroundModel m;
  m.threshold_ = json::NumberAbove(j, "threshold_sigma", 0, 1e3, where);
  m.open_px_ = j.contains("open_px") ? static_cast<int>(json::IntegerIn(j, "open_px", 0, 255, where)) : 3;
  m.close_px_ = j.contains("close_px") ? static_cast<int>(json::IntegerIn(j, "close_px", 0, 255, where)) : 5;
  m.mixture_ = GaussianMixture::FromJson(json::Array(j, "components", -1, where), "mean_cone", cv::Vec3d(-255, -255, 0),
                                         cv::Vec3d(255, 255, 255), where);
  m.BuildTable();
  return m;
}

}  // namespace seeksim::detector::fusion
