#pragma once
// What the green-box detector makes of one snapshot, whichever profile's
// sensors read it (snapshot_sensors.h): the colour-and-foreground mask, and
// the candidates, each a place in the image that could be the box with what
// the sensors read of it. FusionDetector fuses the readings the same way for
// every profile.

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "detector/fusion/box_pose_fit.h"
#include "detector/fusion/evidence.h"
#include "detector/fusion/shape_sensor.h"
#include "sim/rgbd_frame.h"

namespace seeksim::detector::fusion {

// One place of the snapshot that could be the box, with what the sensors made of it.
struct Candidate {
  // Which sensors have read it (colour with the candidate; shape and texture on demand) and what each
  // took, s. A candidate too small to outline or whose face leaves the image has nothing more to read.
  std::array<bool, kNumSensors> read{true, false, false};
  std::array<double, kNumSensors> seconds{};
  cv::Rect bounds;
  cv::Mat mask;                  // 8-bit, within bounds: the candidate's pixels
  cv::Point2f centre;            // image pixels
  cv::Point2f floor_point;       // where the box would stand, projected into the image (the centre
                                 // without a pose): which region a box belongs to, free of the
                                 // parallax of its top
  int area = 0;                  // pixels of the box's colour it holds (the colour sensor's reading)
  BoxObservation view;
  BoxPose guess;                 // Algorithm 3's triangle-similarity pose
  BoxFit fit;                    // seeksim's profile: the silhouette fit from the guess
  std::vector<cv::Point2d> silhouette;
  std::array<cv::Point2d, 4> face;  // the top face in the image
  double face_area_px = 0;
  cv::Mat shown;                 // image-sized: the blob with the holes its print leaves filled
  double visible = 1;            // fraction of the fitted silhouette that `shown` covers
  double shape = 0;              // once read
  ShapeSensor::Parts shape_parts;  // seeksim's profile: what its shape score is made of
  double texture = 0;            // once read
  bool texture_read = true;      // too little of the face showed to judge its print: false (texture 0)
};

struct Snapshot {
  sim::SensorFrame frame;      // the snapshot (its images shared with the caller's, not copied)
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
  PoseUncertainty X_BC_sigma;  // the arm's stated accuracy of X_BC
  double distance = 0;         // camera to box top along the view, m
  double expected_area = 0;    // box top face in pixels at that distance
  cv::Mat object_mask;         // colour AND foreground
  cv::Mat hidden;              // foreground but not the box's colour: what may stand in front of it
  cv::Mat grey;
  std::optional<ShapeSensor::Prepared> keypoints;  // seeksim's profile: ORB over the image, on the first shape reading
  std::vector<Candidate> candidates;
};

}  // namespace seeksim::detector::fusion
