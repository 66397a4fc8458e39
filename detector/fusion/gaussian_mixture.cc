#include "detector/fusion/gaussian_mixture.h"

#include <algorithm>
#include <cmath>
#include <opencv2/ml.hpp>

#include "sim/check.h"
#include "sim/json_fields.h"

namespace seeksim::detector::fusion {

GaussianMixture::GaussianMixture(std::vector<Component> components) : components_(std::move(components)) {
  for (const Component& c : components_) {
    inverses_.push_back(c.covariance.inv());
    log_normalizers_.push_back(-0.5 * std::log(std::pow(2 * M_PI, 3) * cv::determinant(c.covariance)));
  }
}

GaussianMixture GaussianMixture::Fit(const cv::Mat& samples, int components, unsigned seed, double variance_floor) {
  SEEKSIM_THROW_UNLESS(components > 0, "GaussianMixture: " << components << " components");
  SEEKSIM_THROW_UNLESS(samples.type() == CV_64FC1 && samples.cols == 3 && samples.rows >= components,
                       "GaussianMixture: " << samples.rows << " samples of " << samples.cols << " channels for " << components
                                           << " components (3 channels, at least one sample a component)");
  cv::Ptr<cv::ml::EM> em = cv::ml::EM::create();
  em->setClustersNumber(components);
  em->setCovarianceMatrixType(cv::ml::EM::COV_MAT_GENERIC);
  em->setTermCriteria(cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-4));
  cv::theRNG().state = seed;  // EM's k-means initialisation draws from OpenCV's generator
  SEEKSIM_THROW_UNLESS(em->trainEM(samples), "GaussianMixture: EM did not converge");
  const cv::Mat weights = em->getWeights(), means = em->getMeans();
  std::vector<cv::Mat> covs;
  em->getCovs(covs);
  std::vector<Component> fitted;
  for (int k = 0; k < components; ++k) {
    Component c;
    covs[k].convertTo(cv::Mat(c.covariance), CV_64F);
    c.covariance += cv::Matx33d::eye() * (variance_floor * variance_floor);
    c.weight = weights.at<double>(k);
    c.mean = cv::Vec3d(means.at<double>(k, 0), means.at<double>(k, 1), means.at<double>(k, 2));
    fitted.push_back(c);
  }
  return GaussianMixture(std::move(fitted));
}

double GaussianMixture::Mahalanobis(size_t k, const cv::Vec3d& x) const {
  const cv::Vec3d d = x - components_[k].mean;
  return std::sqrt((d.t() * inverses_[k] * d)(0));
}

double GaussianMixture::LogDensity(const cv::Vec3d& x) const {
  // log-sum-exp over the components, so that a colour far from all of them is not a log of 0.
  std::vector<double> terms;
  double top = -INFINITY;
  for (size_t k = 0; k < components_.size(); ++k) {
    if (components_[k].weight <= 0) continue;
    const double m = Mahalanobis(k, x);
    terms.push_back(std::log(components_[k].weight) + log_normalizers_[k] - 0.5 * m * m);
    top = std::max(top, terms.back());
  }
  if (!std::isfinite(top)) return -INFINITY;
  double sum = 0;
  for (double t : terms) sum += std::exp(t - top);
  return top + std::log(sum);
}

nlohmann::json GaussianMixture::ToJson(const std::string& mean_key) const {
  nlohmann::json j = nlohmann::json::array();
  for (const Component& k : components_) {
    nlohmann::json c = nlohmann::json::array();
    for (int i = 0; i < 9; ++i) c.push_back(k.covariance.val[i]);
    j.push_back({{"weight", k.weight}, {mean_key, {k.mean[0], k.mean[1], k.mean[2]}}, {"covariance", c}});
  }
  return j;
}

GaussianMixture GaussianMixture::FromJson(const nlohmann::json& components, const std::string& mean_key, const cv::Vec3d& low,
                                          const cv::Vec3d& high, const std::string& where) {
  SEEKSIM_THROW_UNLESS(components.is_array() && !components.empty(), where << ": field 'components' must be a non-empty array");
  double total_weight = 0;
  std::vector<Component> mixture;
  for (size_t k = 0; k < components.size(); ++k) {
    const std::string at = where + ".components[" + std::to_string(k) + "]";
    const nlohmann::json& c = components[k];
    json::CheckKeys(c, {"weight", mean_key.c_str(), "covariance"}, at);
    Component component;
    component.weight = json::NumberAbove(c, "weight", 0, 1, at);
    total_weight += component.weight;
    const nlohmann::json& mean = json::Array(c, mean_key, 3, at);
    const nlohmann::json& covariance = json::Array(c, "covariance", 9, at);
    for (int i = 0; i < 3; ++i) {
      component.mean[i] = json::NumberIn(mean[i], low[i], high[i], at + ": field '" + mean_key + "[" + std::to_string(i) + "]'");
    }
    cv::Matx33d& cov = component.covariance;
    for (int i = 0; i < 9; ++i) cov.val[i] = json::NumberIn(covariance[i], -1e9, 1e9, at + ": field 'covariance[" + std::to_string(i) + "]'");
    SEEKSIM_THROW_UNLESS(cv::norm(cov - cov.t()) <= 1e-6 * std::max(1.0, cv::norm(cov)), at << ": field 'covariance' is not symmetric");
    cv::Matx31d eigenvalues;
    cv::eigen(cov, eigenvalues);
    SEEKSIM_THROW_UNLESS(eigenvalues(2) > 0, at << ": field 'covariance' is not positive definite (smallest eigenvalue " << eigenvalues(2) << ")");
    mixture.push_back(component);
  }
  SEEKSIM_THROW_UNLESS(std::abs(total_weight - 1) <= 1e-3, where << ": the components' weights sum to " << total_weight << ", not 1");
  return GaussianMixture(std::move(mixture));
}

}  // namespace seeksim::detector::fusion
