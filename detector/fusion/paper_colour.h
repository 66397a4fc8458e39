#pragma once
// Seed 001's colour sensor as section 4.1.1 writes it, for the paper profile
// (issue 38): the image in HSV and a filter with a scalar lower and upper
// bound per channel (cv::inRange, as ColourMask applies it), the bounds learned
// by a support vector machine (cv::ml::SVM) that compares the target's pixels
// with the background's. The SVM (an RBF kernel on H, S and V scaled to
// [0, 1]) learns which colours are the target's; the bounds are the
// per-channel percentiles of the target's training pixels that it accepts, so
// that the target's pixels it rejects (mixed at the outline, in shadow, lit
// to the background's colour) do not widen them. Beside colour_sensor.h,
// seeksim's learner (percentiles of every target pixel, widened by a margin).

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "detector/fusion/colour_sensor.h"

namespace seeksim::detector::fusion {

struct PaperColourOptions {
  int samples_per_class = 3000;   // pixels drawn of the target and of the background (seeded)
  double c = 10;                  // the SVM's C
  double gamma = 20;              // its RBF kernel's gamma, on HSV scaled to [0, 1]
  double low_percentile = 0.5;    // % of the accepted target pixels, per channel
  double high_percentile = 99.5;
  void Validate() const;
};

struct PaperColourModel {
  HsvBounds bounds;
  double training_accuracy = 0;   // the SVM's on its own training pixels, both classes
  double accepted_fraction = 0;   // of the target's training pixels, the share the SVM accepts
  int support_vectors = 0;
};

// Learns from RGB images (CV_8UC3) and 8-bit masks of the target's pixels; the rest of each image is
// background. The draws come from `seed`. Throws seeksim::Error when the images and masks do not pair
// up, or hold no target or no background pixel, or when the SVM accepts none of the target's pixels.
PaperColourModel LearnPaperColour(const std::vector<cv::Mat>& rgb, const std::vector<cv::Mat>& masks, std::uint64_t seed,
                                  const PaperColourOptions& options = {});

}  // namespace seeksim::detector::fusion
