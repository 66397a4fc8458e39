#pragma once
// seeksim's profile of the green-box sensors (snapshot_sensors.h).
//   colour: the HSV box (colour_sensor.h) AND the background model's
//     foreground (background_model.h); its blobs of about the box's size are
//     the candidates, each with the box pose fitted to its outline
//     (box_pose_fit.h: triangle similarity, then least squares);
//   shape: the outline against the fitted silhouette, and RANSAC-verified ORB
//     keypoints (shape_sensor.h);
//   texture: the top face rectified by the fitted pose against the templates
//     (texture_sensor.h);
//   3D: from the blob's top surface where there is depth, else the fit, and
//     the approach's views fitted together.

#include <memory>

#include "detector/fusion/snapshot_sensors.h"
#include "detector/fusion/texture_sensor.h"

namespace seeksim::detector::fusion {

class SeeksimSensors : public SnapshotSensors {
 public:
  explicit SeeksimSensors(std::shared_ptr<const FusionModel> model);
  void Find(Snapshot& snapshot) const override;
  void Read(Snapshot& snapshot, Candidate& candidate, Sensor sensor) const override;
  std::optional<BoxEstimate> Locate(const Snapshot& snapshot, const Candidate& candidate) const override;
  BoxEstimate Refit(const BoxEstimate& estimate, const std::vector<BoxObservation>& more) const override;

 private:
  Candidate Examine(const Snapshot& snapshot, const cv::Mat& labels, int label, const cv::Rect& bounds) const;
  std::optional<BoxEstimate> FromDepth(const Snapshot& snapshot, const Candidate& candidate) const;
  BoxFitOptions FitOptions() const;

  std::shared_ptr<const FusionModel> model_;
  ShapeSensor shape_;
  TextureSensor texture_;
};

// Grey copies of RGB templates.
std::vector<cv::Mat> GreyTemplates(const std::vector<cv::Mat>& rgb);

// The fraction of the polygon's pixels (image coordinates) where the 8-bit mask `shown` is set; 0 for
// a polygon of fewer than three points or no pixels.
double VisibleFraction(const std::vector<cv::Point2d>& silhouette, const cv::Mat& shown);

}  // namespace seeksim::detector::fusion
