#include "scenarios/datasets/model_projection.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace seeksim::scenarios {

double ProjectModel(const PlyModel& model, const Eigen::Isometry3d& X_CM_mm, const sim::CameraIntrinsics& K, const cv::Mat& mask,
                    cv::Mat& zbuf) {
  const int W = mask.cols, H = mask.rows;
  cv::Mat near_mask;
  cv::dilate(mask, near_mask, cv::Mat::ones(3, 3, CV_8UC1));
  zbuf = cv::Mat::zeros(H, W, CV_32FC1);
  long long inside = 0, on_mask = 0;
  for (const Eigen::Vector3i& f : model.faces) {
    const Eigen::Vector3d p[3] = {X_CM_mm * model.vertices_mm[f[0]], X_CM_mm * model.vertices_mm[f[1]], X_CM_mm * model.vertices_mm[f[2]]};
    if (p[0].z() < 50 || p[1].z() < 50 || p[2].z() < 50) continue;  // within 5 cm of the camera: not drawn
    Eigen::Vector2d q[3];
    for (int k = 0; k < 3; ++k) q[k] = *K.Project(p[k]);
    const double area = (q[1] - q[0]).x() * (q[2] - q[0]).y() - (q[1] - q[0]).y() * (q[2] - q[0]).x();
    if (std::abs(area) < 1e-12) continue;  // seen edge-on
    const int c0 = std::max(0, static_cast<int>(std::floor(std::min({q[0].x(), q[1].x(), q[2].x()})))),
              c1 = std::min(W - 1, static_cast<int>(std::ceil(std::max({q[0].x(), q[1].x(), q[2].x()})))),
              r0 = std::max(0, static_cast<int>(std::floor(std::min({q[0].y(), q[1].y(), q[2].y()})))),
              r1 = std::min(H - 1, static_cast<int>(std::ceil(std::max({q[0].y(), q[1].y(), q[2].y()}))));
    for (int row = r0; row <= r1; ++row) {
      for (int col = c0; col <= c1; ++col) {
        // Barycentric weights of the pixel centre; inside with a hair of tolerance so shared edges leave no seam.
        double w[3];
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector2d& a = q[(k + 1) % 3];
          const Eigen::Vector2d& b = q[(k + 2) % 3];
          w[k] = ((b - a).x() * (row - a.y()) - (b - a).y() * (col - a.x())) / area;
        }
        if (w[0] < -1e-6 || w[1] < -1e-6 || w[2] < -1e-6) continue;
        const float z = static_cast<float>(1.0 / (w[0] / p[0].z() + w[1] / p[1].z() + w[2] / p[2].z()));
        // A pixel on the border row or column may belong to a silhouette that only the canvas beyond holds.
        if (col > 0 && row > 0 && col < W - 1 && row < H - 1) {
          ++inside;
          on_mask += near_mask.at<unsigned char>(row, col) != 0;
        }
        float& nearest = zbuf.at<float>(row, col);
        if (nearest == 0 || z < nearest) nearest = z;
      }
    }
  }
  return inside == 0 ? 1.0 : static_cast<double>(on_mask) / inside;
}

}  // namespace seeksim::scenarios
