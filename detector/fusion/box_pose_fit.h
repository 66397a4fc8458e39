#pragma once
// The known box's pose from colour images alone (seed 001, Algorithm 3 and
// section 7's refinement on the approach path). A view contributes the
// outline of the box's blob and the camera pose the arm reports. The box is
// taken to lie flat (roll = pitch = 0), so its pose is (x, y, z, yaw).
//   1. Triangle similarity: distance = length * F / pixels, with the blob's
//      long side and the calibrated focal length F, back-projected through
//      the blob's centre, gives the first guess; the blob's axis its yaw.
//   2. Least squares over every view (Eigen's Levenberg-Marquardt): each
//      outline point's signed distance to the box's projected silhouette,
//      robust to points inside it (an occluder's edge across the blob lies
//      inside the box's silhouette, never outside), from several starts
//      (which end of a cut blob the box continues from, and which way it
//      lies, one view cannot tell; the lowest cost wins). A second pass
//      drops outline points far off the fit for their view, so a partly
//      hidden box still fits.
// The same fit serves one snapshot and the whole approach: more views at
// other positions pin down the distance that one view gets only from size.
// Views are weighted by what each can tell: an outline point's own noise
// (outline_sigma_px) and the error of the camera pose the arm reports, which
// shifts every point of a view alike (BoxObservation::X_BC_sigma). With a
// pose error of 2 mm, a close view's many pixels per millimetre would
// otherwise outvote every farther view, and the approach would end as
// accurate as its last view; weighted, the views' pose errors average out.

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "sim/camera_model.h"

namespace seeksim::detector::fusion {

// The known object: full sizes in metres.
struct BoxDimensions {
  double length = 0.12, width = 0.08, height = 0.05;
};

struct BoxPose {
  Eigen::Vector3d centre_B = Eigen::Vector3d::Zero();
  double yaw = 0;  // rad, of the long side about base z
};

// How far off the camera pose the arm reports can be (one sigma per axis): the arm's stated
// accuracy, never a draw of its error.
struct PoseUncertainty {
  double position_m = 0;
  double angle_rad = 0;
};

// One view of the box: its blob's outline (image pixels) and the camera.
struct BoxObservation {
  std::vector<cv::Point2d> outline;
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
  PoseUncertainty X_BC_sigma;  // of X_BC
  sim::CameraIntrinsics K;
};

struct BoxFit {
  BoxPose pose;
  double rms_px = 0;       // outline points kept, RMS distance to the silhouette
  int points = 0;          // outline points kept
  int views = 0;
  bool converged = false;
};

struct BoxFitOptions {
  int outline_samples = 48;        // per view, evenly along the outline
  double border_px = 2;            // outline points this close to the image border are not the box's edge
  // First pass: a point d px inside the silhouette counts inside_px * atan(d / inside_px), so an
  // occluder's edge across the blob (always inside the box's silhouette, never outside) barely pulls;
  // 0: plain signed distances.
  double inside_px = 3;
  double trim_px = 3;              // second pass: drop points farther than max(trim_px, 3 x their view's median)
  bool multi_start = true;         // the first pass also from the start moved +-L/2 and +-W/2 along the box's
                                   // axes, and from all five turned a quarter turn: the lowest cost wins
  int max_iterations = 60;
  // An outline point's own error (segmentation, pixel noise), px. A view of n points whose pose is
  // off by s px alike (its X_BC_sigma at the box's distance) counts as if each point had error
  // sqrt(outline_sigma_px^2 + n s^2): as one measurement of what the pose error leaves.
  double outline_sigma_px = 1;
  // The box stands on a known floor (its centre half a height above floor_z, base frame): a prior on
  // the centre's height with this sigma, weighted as much as all the outline points together, so
  // that a partly hidden blob, whose size says little about its distance, is fitted where the box
  // can be. NaN: no prior (the height from the views alone).
  double floor_z = NAN;
  double floor_sigma_m = 0.005;
};

// The 8 corners of the box at `pose`.
std::array<Eigen::Vector3d, 8> BoxCorners(const BoxPose& pose, const BoxDimensions& box);
// The 4 corners of its top face, in order around it.
std::array<Eigen::Vector3d, 4> TopFaceCorners(const BoxPose& pose, const BoxDimensions& box);
// The convex silhouette of the box seen at X_BC (image pixels); empty when a corner is behind the camera.
std::vector<cv::Point2d> ProjectSilhouette(const BoxPose& pose, const BoxDimensions& box, const Eigen::Isometry3d& X_BC,
                                           const sim::CameraIntrinsics& K);
// Signed distance of p to a convex polygon's boundary: positive inside.
double SignedDistance(const std::vector<cv::Point2d>& convex, const cv::Point2d& p);

// Step 1: Algorithm 3's distance along the blob centre's ray, and the blob's axis as yaw.
// (The fit below starts from it, slid along the same ray to the floor's height when it knows the floor.)
BoxPose TriangleSimilarityPose(const BoxObservation& view, const BoxDimensions& box, double focal_px);
// Seed 001 section 7's refinement over the snapshots of an approach: each view's triangle similarity,
// weighted by how well it measures. Distance = W F / P is off by D dP / P for a pixel error dP, so a
// view's variance grows as (D / P)^2, as D^4: each view weighs 1 / D^4, and the yaw is the nearest
// view's. Views with fewer than 3 outline points are left out; none where none is left.
std::optional<BoxPose> TriangleSimilarityOverViews(const std::vector<BoxObservation>& views, const BoxDimensions& box, double focal_px);
// Step 2 from `initial`. Throws seeksim::Error on no view or an outline of fewer than 6 points.
BoxFit FitBoxPose(const std::vector<BoxObservation>& views, const BoxDimensions& box, const BoxPose& initial,
                  const BoxFitOptions& options = {});

// The outline of an 8-bit blob mask (the largest outer contour), sampled for the fit.
std::vector<cv::Point2d> BlobOutline(const cv::Mat& mask);

}  // namespace seeksim::detector::fusion
