#pragma once
// The green-box detector of seed 001: colour, shape and texture scores on a
// region of a snapshot, discretized and fused by the naive Bayes network
// (equation 5), and the box's 3D localization (Algorithm 3 triangle
// similarity, or depth and intrinsics when depth is valid).
//
// Reads only the frame's images, K and the camera pose the arm reports.

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "detector/fusion/background_model.h"
#include "detector/fusion/bayes_net.h"
#include "detector/fusion/colour_sensor.h"
#include "detector/fusion/image_region.h"
#include "detector/fusion/levels.h"
#include "detector/fusion/shape_sensor.h"
#include "detector/fusion/texture_sensor.h"
#include "sim/rgbd_frame.h"

namespace seeksim::detector::fusion {

// The known object: full sizes in metres.
struct BoxDimensions {
  double length = 0.12, width = 0.08, height = 0.05;
};

struct FusionOptions {
  // Defaults from the score quantiles `seeksim train-cpt` prints (seed 1).
  LevelThresholds colour{0.15, 0.4, 0.7};
  LevelThresholds shape{0.1, 0.2, 0.35};
  LevelThresholds texture{0.65, 0.75, 0.85};
  double floor_z = 0.0;                 // m, workspace plane in the base frame (a fact of the set-up)
  double min_blob_fraction = 0.15;      // smallest box blob, fraction of the expected area
  void Validate() const;
};

// Everything the detector learns in training, saved as one JSON document
// plus template PNGs in a directory.
struct FusionModel {
  HsvBounds colour;
  BackgroundModel background;
  std::vector<cv::Mat> templates_rgb;   // five views from template_distance, RGB
  double template_distance = 0.5;       // m
  double focal_px = 0;                  // Algorithm 3's calibrated focal length
  BayesNet cpt;
  BoxDimensions box;
  FusionOptions options;
  std::uint64_t seed = 0;               // training seed, recorded

  // Writes DIR/model.json and DIR/template_K.png atomically.
  void Save(const std::string& directory) const;
  // Throws naming the file and field on anything missing or malformed.
  static FusionModel Load(const std::string& directory);
};

struct SensorScores {
  double colour = 0, shape = 0, texture = 0;
};

inline std::array<Eigen::Vector3d, 8> ZeroCorners() {
  std::array<Eigen::Vector3d, 8> corners;
  corners.fill(Eigen::Vector3d::Zero());
  return corners;
}

struct BoxEstimate {
  Eigen::Vector3d centre_B = Eigen::Vector3d::Zero();
  double yaw = 0;                          // rad, of the long side about z
  std::array<Eigen::Vector3d, 8> corners_B = ZeroCorners();
  double triangle_distance = 0;            // m, Algorithm 3 (width * F / pixels)
  bool from_depth = false;
  int pixels = 0;
};

class FusionDetector {
 public:
  explicit FusionDetector(FusionModel model);

  struct Prepared {
    const sim::SensorFrame* frame = nullptr;
    Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
    double distance = 0;         // camera to box top along the view, m
    double expected_area = 0;    // box top face in pixels at that distance
    cv::Mat object_mask;         // colour AND foreground
    ShapeSensor::Prepared shape;
    TextureSensor::Prepared texture;
  };
  // Once per snapshot. X_BC is the camera pose the arm reports; the frame must outlive the result.
  Prepared Prepare(const sim::SensorFrame& frame, const Eigen::Isometry3d& X_BC) const;
  SensorScores Score(const Prepared& prepared, const ImageRegion& region) const;
  Observation Discretize(const SensorScores& scores) const;
  double Posterior(const SensorScores& scores, double prior) const;
  std::optional<BoxEstimate> Localize(const Prepared& prepared, const ImageRegion& region) const;

  const FusionModel& model() const { return model_; }

 private:
  FusionModel model_;
  ShapeSensor shape_;
  TextureSensor texture_;
};

// The 8 corners of a box of `box` dimensions at `centre` with yaw about z.
std::array<Eigen::Vector3d, 8> BoxCorners(const Eigen::Vector3d& centre, double yaw, const BoxDimensions& box);

// Grey copies of RGB templates.
std::vector<cv::Mat> GreyTemplates(const std::vector<cv::Mat>& rgb);

}  // namespace seeksim::detector::fusion
