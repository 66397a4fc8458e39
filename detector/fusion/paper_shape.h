#pragma once
// Seed 001's shape sensor as section 4.1.2 writes it, for the paper profile
// (issue 38): keypoints of the candidate and of each template face, matched by
// brute force (cv::BFMatcher::match), and the percentage of good matches as
// the sensor's output. The paper names SURF, which Debian's OpenCV does not
// have (it is in opencv_contrib's non-free part); SIFT (cv::SIFT, free since
// OpenCV 4.4) is the nearest equivalent, a scale-invariant detector with a
// gradient-histogram descriptor, matched by L2 distance as SURF's would be. A
// match is good where its distance is below `good_distance`. Beside
// shape_sensor.h, seeksim's (ORB, a RANSAC homography and the silhouette).

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <vector>

namespace seeksim::detector::fusion {

struct PaperShapeOptions {
  int features = 500;             // SIFT keypoints kept, at most, per image
  double good_distance = 200;     // L2 distance between SIFT descriptors (their entries 0-255, norm 512)
  int min_keypoints = 4;          // a candidate with fewer scores 0: nothing to match
  void Validate() const;
};

class PaperShapeSensor {
 public:
  // Templates: grey faces of the box (CV_8UC1).
  explicit PaperShapeSensor(const std::vector<cv::Mat>& faces_grey, const PaperShapeOptions& options = {});
  // The share of the candidate's keypoints (inside `roi` of `grey`, where `mask`, the roi's size, is set
  // or empty) whose best match in a template is good, the best over the templates: in [0, 1].
  double Score(const cv::Mat& grey, const cv::Rect& roi, const cv::Mat& mask = cv::Mat()) const;

 private:
  PaperShapeOptions options_;
  cv::Ptr<cv::SIFT> sift_;
  std::vector<cv::Mat> descriptors_;  // each template's
};

}  // namespace seeksim::detector::fusion
