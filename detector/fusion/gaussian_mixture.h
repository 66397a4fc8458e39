#pragma once
// A Gaussian mixture over 3-channel colours, fitted by expectation
// maximization (cv::ml::EM, full covariances), with its density (seed 001's
// equation 4). What both background models share: seeksim's over the HSV cone
// (background_model.h) and the paper profile's over RGB (paper_background.h).

#include <opencv2/core.hpp>
#include <vector>

namespace seeksim::detector::fusion {

struct GaussianMixture {
  std::vector<double> weights;
  std::vector<cv::Vec3d> means;
  std::vector<cv::Matx33d> covariances;

  // Fits `components` Gaussians to `samples` (CV_64FC1, one colour a row, 3 columns); EM's k-means
  // start draws from OpenCV's generator, seeded with `seed`. Adds variance_floor^2 to each variance
  // (rendered colours are few and exact, and EM's components would collapse on them). Throws
  // seeksim::Error on too few samples or when EM fails.
  static GaussianMixture Fit(const cv::Mat& samples, int components, unsigned seed, double variance_floor);
  // log of sum_k w_k N(x; mu_k, Sigma_k).
  double LogDensity(const cv::Vec3d& x) const;
};

}  // namespace seeksim::detector::fusion
