#include "detector/fusion/gaussian_mixture.h"

#include <algorithm>
#include <cmath>
#include <opencv2/ml.hpp>

#include "sim/check.h"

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

}  // namespace seeksim::detector::fusion
