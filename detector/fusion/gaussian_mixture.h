#pragma once
// A Gaussian mixture over 3-channel colours, fitted by expectation
// maximization (cv::ml::EM, full covariances), with each component's
// Mahalanobis distance and the mixture's density (seed 001's equation 4). What
// both background models share: seeksim's over the HSV cone
// (background_model.h) and the paper profile's over RGB (paper_background.h).

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace seeksim::detector::fusion {

class GaussianMixture {
 public:
  struct Component {
    double weight = 0;
    cv::Vec3d mean;
    cv::Matx33d covariance;
  };

  GaussianMixture() = default;
  // The components as given (covariances positive definite); their inverses and normalizers once.
  explicit GaussianMixture(std::vector<Component> components);
  // Fits `components` Gaussians to `samples` (CV_64FC1, one colour a row, 3 columns); EM's k-means
  // start draws from OpenCV's generator, seeded with `seed`. Adds variance_floor^2 to each variance
  // (rendered colours are few and exact, and EM's components would collapse on them). Throws
  // seeksim::Error on too few samples or when EM fails.
  static GaussianMixture Fit(const cv::Mat& samples, int components, unsigned seed, double variance_floor);

  const std::vector<Component>& components() const { return components_; }
  // The Mahalanobis distance of x from component k.
  double Mahalanobis(size_t k, const cv::Vec3d& x) const;
  // log of sum_k w_k N(x; mu_k, Sigma_k).
  double LogDensity(const cv::Vec3d& x) const;

  // The components as a JSON array of {weight, <mean_key>: [3], covariance: [9]}.
  nlohmann::json ToJson(const std::string& mean_key) const;
  // Read back, every field checked (naming `where` and the field): weights in (0, 1] that sum to 1,
  // means within [low, high] per channel, covariances symmetric and positive definite.
  static GaussianMixture FromJson(const nlohmann::json& components, const std::string& mean_key, const cv::Vec3d& low,
                                  const cv::Vec3d& high, const std::string& where);

 private:
  std::vector<Component> components_;
  std::vector<cv::Matx33d> inverses_;
  std::vector<double> log_normalizers_;  // log of 1 / sqrt((2 pi)^3 |Sigma_k|)
};

}  // namespace seeksim::detector::fusion
