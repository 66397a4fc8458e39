#include "scenarios/report/overlay_drawing.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/ground_truth.h"

namespace seeksim::scenarios {

std::optional<cv::Point> ProjectToImage(const sim::SensorFrame& frame, const Eigen::Vector3d& p_B) {
  const auto uv = frame.intrinsics.Project(frame.X_BC.inverse() * p_B);
  if (!uv) return std::nullopt;
  return cv::Point(static_cast<int>(std::lround(uv->x())), static_cast<int>(std::lround(uv->y())));
}

void Line3d(cv::Mat& image, const sim::SensorFrame& frame, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
            const cv::Scalar& colour, int thickness) {
  const auto pa = ProjectToImage(frame, a), pb = ProjectToImage(frame, b);
  if (pa && pb) cv::line(image, *pa, *pb, colour, thickness, cv::LINE_AA);
}

void Box3d(cv::Mat& image, const sim::SensorFrame& frame, const Eigen::Vector3d& centre, const Eigen::Vector3d& size,
           const cv::Scalar& colour, int thickness) {
  const auto c = sim::BoxCorners(Eigen::Isometry3d::Identity(), centre, 0.5 * size);
  // Corners differing in one bit share an edge.
  for (int i = 0; i < 8; ++i) {
    for (int k = 0; k < 3; ++k) {
      if (!(i & (1 << k))) Line3d(image, frame, c[i], c[i | (1 << k)], colour, thickness);
    }
  }
}

void Label(cv::Mat& image, const std::string& text, cv::Point at, const cv::Scalar& colour, double scale) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
  const cv::Rect box(at.x - 2, at.y - 2, size.width + 4, size.height + baseline + 4);
  cv::Mat roi = image(box & cv::Rect(0, 0, image.cols, image.rows));
  roi *= 0.35;
  cv::putText(image, text, {at.x, at.y + size.height}, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

}  // namespace seeksim::scenarios
