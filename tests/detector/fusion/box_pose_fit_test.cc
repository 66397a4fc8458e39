// The monocular box pose: triangle similarity, the silhouette least squares over one and several
// views, robustness to a hidden part of the outline.

#include "detector/fusion/box_pose_fit.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>
#include <tuple>

#include "sim/check.h"

namespace seeksim::detector::fusion {
namespace {

const BoxDimensions kBox;

// The optical frame `height` above (x, y) on the floor, looking straight down (image right = world -y,
// image down = world -x), as the ST12's hand camera looks at a region.
Eigen::Isometry3d LookDownPose(const Eigen::Vector2d& centre, double height) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(centre.x(), centre.y(), height);
  X.linear() << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  return X;
}

sim::CameraIntrinsics Camera() { return sim::CameraIntrinsics::FromFovy(45 * M_PI / 180, 640, 480); }

// The box's silhouette at `pose` seen from X_BC, drawn as a mask, and its outline.
BoxObservation View(const BoxPose& pose, const Eigen::Isometry3d& X_BC, const cv::Rect& hidden = {}) {
  BoxObservation v;
  v.K = Camera();
  v.X_BC = X_BC;
  std::vector<cv::Point> polygon;
  for (const cv::Point2d& p : ProjectSilhouette(pose, kBox, X_BC, v.K)) polygon.emplace_back(cvRound(p.x), cvRound(p.y));
  cv::Mat mask = cv::Mat::zeros(480, 640, CV_8UC1);
  cv::fillConvexPoly(mask, polygon, cv::Scalar(255));
  if (hidden.area() > 0) mask(hidden & cv::Rect(0, 0, 640, 480)).setTo(0);
  v.outline = BlobOutline(mask);
  return v;
}

// The bounding box of a view's outline (image pixels).
cv::Rect OutlineBounds(const BoxObservation& view) {
  std::vector<cv::Point2f> pts;
  for (const cv::Point2d& p : view.outline) pts.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  return cv::boundingRect(pts);
}

double YawError(double a, double b) { return std::abs(std::remainder(a - b, M_PI)); }

TEST(BoxPoseFitTest, SignedDistanceIsPositiveInsideAndZeroOnTheBoundary) {
  const std::vector<cv::Point2d> square = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  EXPECT_NEAR(SignedDistance(square, {5, 5}), 5.0, 1e-12);
  EXPECT_NEAR(SignedDistance(square, {10, 5}), 0.0, 1e-12);
  EXPECT_NEAR(SignedDistance(square, {13, 5}), -3.0, 1e-12);
  EXPECT_NEAR(SignedDistance(square, {13, 14}), -5.0, 1e-12);
}

TEST(BoxPoseFitTest, TriangleSimilarityGivesTheDistanceFromTheApparentLength) {
  const BoxPose truth{Eigen::Vector3d(0.30, 0.05, 0.025), 0.0};
  const Eigen::Isometry3d X_BC = LookDownPose({0.30, 0.05}, 0.55);
  const BoxPose guess = TriangleSimilarityPose(View(truth, X_BC), kBox, Camera().fx);
  // Within a few percent of the distance: the blob's long side includes a sliver of side face.
  EXPECT_LT((guess.centre_B - truth.centre_B).norm(), 0.03);
  EXPECT_LT(YawError(guess.yaw, truth.yaw), 3 * M_PI / 180);
}

// An approach: a far view off to the side (its blob shows a side face, so it measures the box too near)
// and a near view from above. The near view outweighs the far one by (D_far / D_near)^4, so the
// refined position is nearer the truth than the plain mean of the two, and its yaw is the near view's.
TEST(BoxPoseFitTest, TriangleSimilarityOverAnApproachTrustsTheNearViewsMost) {
  const BoxPose truth{Eigen::Vector3d(0.30, 0.05, 0.025), 0.4};
  const BoxObservation far = View(truth, LookDownPose({0.10, 0.25}, 0.85)), near = View(truth, LookDownPose({0.30, 0.05}, 0.35));
  const BoxPose a = TriangleSimilarityPose(far, kBox, Camera().fx), b = TriangleSimilarityPose(near, kBox, Camera().fx);
  const std::optional<BoxPose> over = TriangleSimilarityOverViews({far, near}, kBox, Camera().fx);
  ASSERT_TRUE(over.has_value());
  const BoxPose& refined = *over;
  const Eigen::Vector3d mean = (a.centre_B + b.centre_B) / 2;
  EXPECT_LT((refined.centre_B - truth.centre_B).norm(), (mean - truth.centre_B).norm());
  EXPECT_LT((refined.centre_B - b.centre_B).norm(), 0.1 * (a.centre_B - b.centre_B).norm());
  EXPECT_DOUBLE_EQ(refined.yaw, b.yaw);
  // Views without an outline are left out; with none at all there is no estimate.
  BoxObservation empty = near;
  empty.outline.clear();
  EXPECT_TRUE(TriangleSimilarityOverViews({empty, near}, kBox, Camera().fx)->centre_B.isApprox(b.centre_B));
  EXPECT_FALSE(TriangleSimilarityOverViews({empty}, kBox, Camera().fx).has_value());
}

TEST(BoxPoseFitTest, OneViewFitsThePoseInThreeDimensionsWithinAMillimetre) {
  for (const BoxPose& truth : {BoxPose{Eigen::Vector3d(0.32, -0.12, 0.025), 0.5}, BoxPose{Eigen::Vector3d(0.25, 0.10, 0.025), -1.2}}) {
    const Eigen::Isometry3d X_BC = LookDownPose({0.30, -0.05}, 0.45);
    const BoxObservation view = View(truth, X_BC);
    BoxPose start = TriangleSimilarityPose(view, kBox, Camera().fx);
    const BoxFit fit = FitBoxPose({view}, kBox, start);
    EXPECT_TRUE(fit.converged);
    EXPECT_LT((fit.pose.centre_B - truth.centre_B).norm(), 0.001) << fit.pose.centre_B.transpose();
    EXPECT_LT(YawError(fit.pose.yaw, truth.yaw), 0.5 * M_PI / 180);
    EXPECT_LT(fit.rms_px, 1.0);
  }
}

TEST(BoxPoseFitTest, AllViewsTogetherPinTheDistanceThatOneFarViewLeavesLoose) {
  const BoxPose truth{Eigen::Vector3d(0.28, 0.20, 0.025), 0.3};
  std::vector<BoxObservation> views;
  for (const auto& [x, y, h] : {std::tuple{0.10, 0.25, 0.85}, std::tuple{0.28, 0.20, 0.35}, std::tuple{0.30, 0.18, 0.25}}) {
    views.push_back(View(truth, LookDownPose({x, y}, h)));
  }
  const BoxPose start{truth.centre_B + Eigen::Vector3d(0.02, -0.015, 0.03), truth.yaw + 0.1};
  const BoxFit far = FitBoxPose({views.front()}, kBox, start);
  const BoxFit all = FitBoxPose(views, kBox, start);
  EXPECT_EQ(all.views, 3);
  EXPECT_LT((all.pose.centre_B - truth.centre_B).norm(), 0.001);
  EXPECT_LE((all.pose.centre_B - truth.centre_B).norm(), (far.pose.centre_B - truth.centre_B).norm() + 1e-4);
}

TEST(BoxPoseFitTest, AHiddenCornerIsTrimmedAway) {
  const BoxPose truth{Eigen::Vector3d(0.30, 0.0, 0.025), 0.2};
  const Eigen::Isometry3d X_BC = LookDownPose({0.30, 0.0}, 0.40);
  const BoxObservation whole = View(truth, X_BC);
  const cv::Rect box = OutlineBounds(whole);
  const BoxObservation part = View(truth, X_BC, cv::Rect(box.x, box.y, box.width / 3, box.height / 3));
  const BoxFit fit = FitBoxPose({part}, kBox, TriangleSimilarityPose(whole, kBox, Camera().fx));
  EXPECT_LT((fit.pose.centre_B - truth.centre_B).norm(), 0.003);
  EXPECT_LT(fit.points, 48);  // the occluded edge's points were dropped
}

TEST(BoxPoseFitTest, TheFloorPriorFitsAHalfHiddenFarBoxWhereItCanStand) {
  // Seen from 0.85 m with half its blob hidden (under a bench), the outline alone leaves the distance
  // loose; knowing the box stands on the floor pins it.
  const BoxPose truth{Eigen::Vector3d(0.22, 0.08, 0.025), 0.7};
  const Eigen::Isometry3d X_BC = LookDownPose({0.30, 0.0}, 0.85);
  const cv::Rect box = OutlineBounds(View(truth, X_BC));
  const BoxObservation half = View(truth, X_BC, cv::Rect(box.x, box.y, box.width / 2, box.height + 1));
  const BoxPose start = TriangleSimilarityPose(half, kBox, Camera().fx);
  BoxFitOptions on_floor;
  on_floor.floor_z = 0.0;
  const BoxFit fit = FitBoxPose({half}, kBox, start, on_floor);
  EXPECT_NEAR(fit.pose.centre_B.z(), truth.centre_B.z(), 0.002);
  EXPECT_LT((fit.pose.centre_B - truth.centre_B).norm(), 0.006) << fit.pose.centre_B.transpose();
  EXPECT_LT((fit.pose.centre_B - truth.centre_B).norm(),
            (FitBoxPose({half}, kBox, start).pose.centre_B - truth.centre_B).norm());
  BoxFitOptions bad;
  bad.floor_z = 0.0;
  bad.floor_sigma_m = 0;
  EXPECT_THROW(FitBoxPose({half}, kBox, start, bad), Error);
}

TEST(BoxPoseFitTest, AnOccludersEdgeAcrossTheBlobDoesNotPullTheFit) {
  // A bench over 40% of the box, seen from 0.85 m: the blob's cut edge lies inside the box's
  // silhouette. With plain signed distances the first pass shrinks and shifts the box towards the
  // visible part (the trim then keeps the wrong points); counted robustly inside, the cut barely
  // pulls and the fit finds the box the visible edges bound.
  const BoxPose truth{Eigen::Vector3d(0.36, -0.02, 0.025), 0.65};
  const Eigen::Isometry3d X_BC = LookDownPose({0.38, -0.10}, 0.85);
  const cv::Rect box = OutlineBounds(View(truth, X_BC));
  const BoxObservation cut = View(truth, X_BC, cv::Rect(box.x, box.y, box.width * 2 / 5, box.height + 1));
  const BoxPose start = TriangleSimilarityPose(cut, kBox, Camera().fx);
  BoxFitOptions robust;
  robust.floor_z = 0.0;
  BoxFitOptions plain = robust;
  plain.inside_px = 0;
  const double robust_error = (FitBoxPose({cut}, kBox, start, robust).pose.centre_B - truth.centre_B).norm();
  const double plain_error = (FitBoxPose({cut}, kBox, start, plain).pose.centre_B - truth.centre_B).norm();
  EXPECT_LT(robust_error, 0.004);
  EXPECT_LT(robust_error, plain_error);
}

TEST(BoxPoseFitTest, ABoxShowingOneEndIsFittedUnderItsOccluderFromSeveralStarts) {
  // Two thirds of the box's image hidden: what shows is squarer than the box and centred off it, so
  // the triangle-similarity start lies at the visible end and often the wrong way round. From one
  // start the fit mostly settles there; from the start moved along the box's axes and turned a
  // quarter turn, the lowest cost is mostly the true pose. Over yaws, so that the visible part's long
  // side runs either way. Where the box lies along the image's axes the visible part is a rectangle
  // that a box the other way round, cut on two sides, explains as well: one view cannot tell them
  // apart (the approach's other views do), so not every yaw is asked of it.
  const Eigen::Isometry3d X_BC = LookDownPose({0.38, -0.10}, 0.85);
  BoxFitOptions multi;
  multi.floor_z = 0.0;
  BoxFitOptions single = multi;
  single.multi_start = false;
  int multi_right = 0, single_right = 0;
  const double yaws[] = {0.0, 0.4, 0.8, 1.2, 1.6, 2.0, 2.4, 2.8};
  for (const double yaw : yaws) {
    const BoxPose truth{Eigen::Vector3d(0.36, -0.02, 0.025), yaw};
    const cv::Rect box = OutlineBounds(View(truth, X_BC));
    const BoxObservation cut = View(truth, X_BC, cv::Rect(box.x, box.y, box.width * 2 / 3, box.height + 1));
    const BoxPose start = TriangleSimilarityPose(cut, kBox, Camera().fx);
    const BoxFit m = FitBoxPose({cut}, kBox, start, multi), s = FitBoxPose({cut}, kBox, start, single);
    multi_right += (m.pose.centre_B - truth.centre_B).norm() < 0.005 && YawError(m.pose.yaw, yaw) < 3 * M_PI / 180;
    single_right += (s.pose.centre_B - truth.centre_B).norm() < 0.005 && YawError(s.pose.yaw, yaw) < 3 * M_PI / 180;
  }
  EXPECT_GE(multi_right, 6);
  EXPECT_LE(single_right, 3);
}

// The median of the fused error (m, in the floor plane) over `draws` approaches whose reported camera
// poses are off by 2 mm / 0.2 deg about the camera, the first `n` views of a far off-centre look and
// three closer ones straight above; with `stated`, the views carry that accuracy.
double ApproachMedianError(int n, bool stated, int draws) {
  const BoxPose truth{Eigen::Vector3d(0.30, -0.10, 0.025), 0.5};
  const std::tuple<double, double, double> looks[] = {{0.42, -0.04, 0.75}, {0.30, -0.10, 0.50}, {0.30, -0.10, 0.30}, {0.30, -0.10, 0.22}};
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0, 1);
  const double sigma_m = 0.002, sigma_rad = 0.2 * M_PI / 180;
  std::vector<double> errors;
  for (int d = 0; d < draws; ++d) {
    std::vector<BoxObservation> views;
    for (int i = 0; i < n; ++i) {
      const auto& [x, y, h] = looks[i];
      const Eigen::Isometry3d X_true = LookDownPose({x, y}, h);
      BoxObservation v = View(truth, X_true);
      v.X_BC.translation() += sigma_m * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
      const Eigen::Vector3d turn = sigma_rad * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
      v.X_BC.linear() = Eigen::AngleAxisd(turn.norm(), turn.normalized()).toRotationMatrix() * X_true.linear();
      if (stated) v.X_BC_sigma = {sigma_m, sigma_rad};
      views.push_back(v);
    }
    BoxFitOptions o;
    o.floor_z = 0.0;
    o.multi_start = false;
    const BoxFit fit = FitBoxPose(views, kBox, TriangleSimilarityPose(views.front(), kBox, Camera().fx), o);
    errors.push_back((fit.pose.centre_B - truth.centre_B).head<2>().norm());
  }
  std::nth_element(errors.begin(), errors.begin() + draws / 2, errors.end());
  return errors[draws / 2];
}

TEST(BoxPoseFitTest, ViewsWeightedByTheArmsStatedAccuracyAverageItsPoseErrorOut) {
  // Unweighted, the closest view's many pixels per millimetre outvote the others and the fit is about
  // as good as that view; weighted, each view counts for what its pose error leaves it, and every
  // closer view lowers the error.
  const int draws = 40;
  const double unweighted = ApproachMedianError(4, false, draws), weighted = ApproachMedianError(4, true, draws);
  EXPECT_LT(weighted, 0.85 * unweighted) << weighted << " vs " << unweighted;
  const double two = ApproachMedianError(2, true, draws), three = ApproachMedianError(3, true, draws);
  EXPECT_LT(weighted, three);
  EXPECT_LT(three, two);
  // One view: the weight scales every point alike and the fit is the same.
  const BoxPose truth{Eigen::Vector3d(0.30, -0.10, 0.025), 0.5};
  BoxObservation view = View(truth, LookDownPose({0.42, -0.04}, 0.75));
  BoxFitOptions o;
  o.floor_z = 0.0;
  const BoxPose start = TriangleSimilarityPose(view, kBox, Camera().fx);
  const BoxFit plain = FitBoxPose({view}, kBox, start, o);
  view.X_BC_sigma = {0.002, 0.0035};
  EXPECT_LT((FitBoxPose({view}, kBox, start, o).pose.centre_B - plain.pose.centre_B).norm(), 1e-5);
  view.X_BC_sigma.position_m = NAN;
  EXPECT_THROW(FitBoxPose({view}, kBox, start, o), Error);
  view.X_BC_sigma = {};
  o.outline_sigma_px = 0;
  EXPECT_THROW(FitBoxPose({view}, kBox, start, o), Error);
}

TEST(BoxPoseFitTest, NoViewOrTooFewPointsAreErrors) {
  EXPECT_THROW(FitBoxPose({}, kBox, BoxPose{}), Error);
  BoxObservation v;
  v.K = Camera();
  v.outline = {{1, 1}, {2, 2}};
  EXPECT_THROW(FitBoxPose({v}, kBox, BoxPose{}), Error);
  EXPECT_THROW(TriangleSimilarityPose(v, kBox, 500), Error);
}

}  // namespace
}  // namespace seeksim::detector::fusion
