#pragma once
// The green-box detector of seed 001: colour, shape and texture scores on a
// region of a snapshot, discretized and fused by the naive Bayes network
// (equation 5), and the box's 3D pose.
//
// A snapshot is prepared once: the colour-and-foreground mask and its blobs
// of about the box's size (the candidates), each with the box pose fitted to
// its outline (box_pose_fit.h: triangle similarity, then least squares). That
// is the colour sensor's reading. The shape score (outline against the fitted
// silhouette, RANSAC-verified keypoints) and the texture score (the rectified
// top face against the templates) are read on demand, once per candidate: a
// region reads its sensors in the model's learned order (sensor_order.h) on
// the candidates standing in it (by their fitted floor points, so that a box
// on a region's edge belongs to one region, not neither) and stops once the
// search's decision is settled. A region then scores the colour that fills
// it and the candidate standing in it that the network finds likeliest the
// box. With depth (an RGB-D camera), the pose comes from the blob's top
// surface instead.
//
// Reads only the frame's images, K and the camera pose the arm reports.

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "detector/fusion/bayes_net.h"
#include "detector/fusion/box_pose_fit.h"
#include "detector/fusion/fusion_model.h"
#include "detector/fusion/colour_sensor.h"
#include "detector/fusion/evidence.h"
#include "detector/fusion/image_region.h"
#include "detector/fusion/levels.h"
#include "detector/fusion/sensor_order.h"
#include "detector/fusion/shape_sensor.h"
#include "detector/fusion/texture_sensor.h"
#include "sim/rgbd_frame.h"

namespace seeksim::detector::fusion {

// One blob of the snapshot that could be the box, with what the sensors made of it.
struct Candidate {
  // Which sensors have read it (colour with the blob; shape and texture on demand) and what each took,
  // s. A blob too small to outline or whose face leaves the image has nothing more to read.
  std::array<bool, kNumSensors> read{true, false, false};
  std::array<double, kNumSensors> seconds{};
  cv::Rect bounds;
  cv::Mat mask;                  // 8-bit, within bounds
  cv::Point2f centre;            // image pixels
  cv::Point2f floor_point;       // where the fitted box stands, projected into the image (the centre
                                 // without a fit): which region a box belongs to, free of the
                                 // parallax of its top
  int area = 0;
  BoxObservation view;
  BoxPose guess;                 // Algorithm 3's triangle-similarity pose, the fit's start
  BoxFit fit;
  std::vector<cv::Point2d> silhouette;
  std::array<cv::Point2d, 4> face;  // the fitted top face in the image
  double face_area_px = 0;
  cv::Mat shown;                 // image-sized: the blob with the holes its print leaves filled
  double visible = 0;            // fraction of the fitted silhouette that `shown` covers
  ShapeSensor::Parts shape;      // once read
  double texture = 0;            // once read
  bool texture_read = true;      // too little of the face showed to judge its print: false (texture 0)
};

class FusionDetector {
 public:
  explicit FusionDetector(FusionModel model);

  struct Prepared {
    sim::SensorFrame frame;      // the snapshot (its images shared with the caller's, not copied)
    Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
    double distance = 0;         // camera to box top along the view, m
    double expected_area = 0;    // box top face in pixels at that distance
    cv::Mat object_mask;         // colour AND foreground
    cv::Mat hidden;              // foreground but not the box's colour: what may stand in front of it
    cv::Mat grey;
    std::optional<ShapeSensor::Prepared> keypoints;  // ORB over the image, on the first shape reading
    std::vector<Candidate> candidates;
  };
  // Once per snapshot: the colour sensor's reading. X_BC is the camera pose the arm reports,
  // X_BC_sigma the arm's stated accuracy (it weights the view in a fit over several).
  Prepared Prepare(const sim::SensorFrame& frame, const Eigen::Isometry3d& X_BC, const PoseUncertainty& X_BC_sigma = {}) const;
  // One sensor's reading of a candidate of `prepared`, unless it has one; timed into candidate.seconds.
  void Read(Prepared& prepared, Candidate& candidate, Sensor sensor) const;
  // Every sensor on every candidate, as a detector without a sensor order reads a snapshot.
  void ReadAll(Prepared& prepared) const;

  // A region judged: its scores (a sensor skipped unread), their evidence, the candidate they are of
  // (none where no candidate stands in the region), whether and how the look was settled early, and
  // the time the sensors read took on the region's candidates (including readings made before).
  struct Judgement {
    SensorScores scores;
    Evidence evidence;
    std::optional<size_t> candidate;  // its index in the Prepared's candidates
    Settled settled = Settled::kOpen;
    std::array<double, kNumSensors> seconds{};
    double region_colour = 0;  // the colour that fills the region, whatever stands in it
  };
  // Reads the sensors of the region's candidates in the model's order and stops once `settle`
  // decides the look whatever the rest could read: with the sensors skipped left out, the posterior
  // lies on the side the whole reading would give. A candidate that cannot be the region's likeliest
  // whatever it reads is read no further. The default Settle reads every sensor.
  Judgement Judge(Prepared& prepared, const ImageRegion& region, const Settle& settle = {}) const;
  // Reads only until the region's likeliest candidate is known (in the model's order), leaving the
  // rest of its sensors unread: for one of several views whose evidence multiplies, read on by Complete.
  Judgement Choose(Prepared& prepared, const ImageRegion& region) const;
  // One of several views of the same place (an approach's): its snapshot and what Choose made of it.
  struct View {
    Prepared prepared;
    Judgement judged;
  };
  // The views' evidence together (the product). Their candidates' sensors are read in the model's
  // order, each sensor across every view before the next, until `settle` decides the product
  // whatever the rest could read (a sensor left unread is left out of a view's evidence); the default
  // Settle reads every sensor. `settled`, when given, says whether and how it stopped early.
  Evidence Complete(std::vector<View>& views, const Settle& settle = {}, Settled* settled = nullptr) const;
  // Every sensor: Judge's scores with the default Settle.
  SensorScores Score(Prepared& prepared, const ImageRegion& region) const;
  Observation Discretize(const SensorScores& scores) const;
  // What the scores say about presence (Eq. 5 without its prior) and the posterior with a prior.
  Evidence Likelihoods(const SensorScores& scores) const;
  double Posterior(const SensorScores& scores, double prior) const;
  // The box at the region's likeliest candidate (every sensor read), or at a candidate Judge chose.
  std::optional<BoxEstimate> Localize(Prepared& prepared, const ImageRegion& region) const;
  std::optional<BoxEstimate> Locate(const Prepared& prepared, const Candidate& candidate) const;
  // The pose fitted to every view of `estimate` and `more` together (the approach's refinement).
  BoxEstimate Refit(const BoxEstimate& estimate, const std::vector<BoxObservation>& more) const;

  const FusionModel& model() const { return model_; }

 private:
  Candidate Examine(const sim::SensorFrame& frame, const Eigen::Isometry3d& X_BC, const cv::Mat& labels, int label,
                    const cv::Rect& bounds) const;
  double RegionColour(const Prepared& prepared, const ImageRegion& region) const;
  // A candidate's scores as far as its sensors have read.
  SensorScores CandidateScores(const Prepared& prepared, double region_colour, const Candidate& candidate) const;
  std::optional<BoxEstimate> FromDepth(const Prepared& prepared, const Candidate& candidate) const;
  // Judge, or with `until_chosen` Choose.
  Judgement ReadRegion(Prepared& prepared, const ImageRegion& region, const Settle& settle, bool until_chosen) const;
  BoxFitOptions FitOptions() const;

  FusionModel model_;
  ShapeSensor shape_;
  TextureSensor texture_;
};

// Grey copies of RGB templates.
std::vector<cv::Mat> GreyTemplates(const std::vector<cv::Mat>& rgb);

// The fraction of the polygon's pixels (image coordinates) where the 8-bit mask `shown` is set; 0 for
// a polygon of fewer than three points or no pixels.
double VisibleFraction(const std::vector<cv::Point2d>& silhouette, const cv::Mat& shown);

}  // namespace seeksim::detector::fusion
