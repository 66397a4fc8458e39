// The fusion's sensors on hand-made images: the texture sensor on rectified faces, the shape
// sensor's silhouette overlap and keypoint verification, and the discretization's learned cut-offs.

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "detector/fusion/bayes_net.h"
#include "detector/fusion/levels.h"
#include "detector/fusion/shape_sensor.h"
#include "detector/fusion/texture_sensor.h"
#include "sim/check.h"

namespace seeksim::detector::fusion {
namespace {

// A printed face: text, a ring and bars, dark on light grey.
cv::Mat PrintedFace(const std::string& word, int seed) {
  cv::Mat f(100, 150, CV_8UC1, cv::Scalar(170));
  cv::putText(f, word, {8, 45}, cv::FONT_HERSHEY_DUPLEX, 1.0, cv::Scalar(40), 3, cv::LINE_AA);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> x(10, 140), y(55, 90), r(5, 14);
  for (int i = 0; i < 6; ++i) cv::circle(f, {x(rng), y(rng)}, r(rng), cv::Scalar(40), 2, cv::LINE_AA);
  return f;
}

// `face` pasted into a 640 x 480 image as the quadrilateral `corners` (a homography).
cv::Mat Seen(const cv::Mat& face, const std::array<cv::Point2d, 4>& corners) {
  const std::vector<cv::Point2f> from = {{0, 0}, {149, 0}, {149, 99}, {0, 99}};
  const std::vector<cv::Point2f> to = {corners[0], corners[1], corners[2], corners[3]};
  cv::Mat image(480, 640, CV_8UC1, cv::Scalar(200));
  cv::warpPerspective(face, image, cv::getPerspectiveTransform(from, to), image.size(), cv::INTER_LINEAR,
                      cv::BORDER_TRANSPARENT);
  return image;
}

const std::array<cv::Point2d, 4> kQuad = {cv::Point2d(200, 150), cv::Point2d(420, 190), cv::Point2d(400, 330),
                                          cv::Point2d(180, 290)};

TEST(TextureSensorTest, TheBoxsPrintScoresHighAnotherPrintOrAPlainFaceLow) {
  const cv::Mat box = PrintedFace("SEEK", 1);
  const TextureSensor sensor(std::vector<cv::Mat>{box});
  EXPECT_GT(sensor.Score(Seen(box, kQuad), kQuad), 0.8);
  // Half a turn is the same box.
  const std::array<cv::Point2d, 4> turned = {kQuad[2], kQuad[3], kQuad[0], kQuad[1]};
  EXPECT_GT(sensor.Score(Seen(box, kQuad), turned), 0.8);
  EXPECT_LT(sensor.Score(Seen(PrintedFace("TEA!", 9), kQuad), kQuad), 0.5);
  EXPECT_LT(sensor.Score(Seen(cv::Mat(100, 150, CV_8UC1, cv::Scalar(120)), kQuad), kQuad), 0.1);
  // Scoring does not change the sensor (its templates are shared, never blurred in place).
  const double again = sensor.Score(Seen(box, kQuad), kQuad);
  for (int i = 0; i < 5; ++i) sensor.Score(Seen(box, {kQuad[0] * 0.5, kQuad[1] * 0.5, kQuad[2] * 0.5, kQuad[3] * 0.5}), kQuad);
  EXPECT_DOUBLE_EQ(sensor.Score(Seen(box, kQuad), kQuad), again);
}

TEST(TextureSensorTest, BadTemplatesAndImagesAreErrors) {
  EXPECT_THROW(TextureSensor(std::vector<cv::Mat>{}), Error);
  EXPECT_THROW(TextureSensor(std::vector<cv::Mat>{cv::Mat(10, 10, CV_8UC1)}), Error);
  const TextureSensor sensor(std::vector<cv::Mat>{PrintedFace("SEEK", 1)});
  EXPECT_THROW(sensor.Score(cv::Mat(), kQuad), Error);
}

TEST(ShapeSensorTest, SilhouetteOverlapSeparatesABoxFromARoundTin) {
  cv::Mat rect = cv::Mat::zeros(100, 150, CV_8UC1), disc = cv::Mat::zeros(100, 150, CV_8UC1);
  cv::rectangle(rect, {15, 20}, {134, 79}, cv::Scalar(255), cv::FILLED);
  cv::circle(disc, {75, 50}, 45, cv::Scalar(255), cv::FILLED);
  const cv::Rect bounds(100, 100, 150, 100);
  const std::vector<cv::Point2d> box = {{115, 120}, {234, 120}, {234, 179}, {115, 179}};
  EXPECT_GT(SilhouetteIou(rect, bounds, box, {640, 480}), 0.95);
  EXPECT_LT(SilhouetteIou(disc, bounds, box, {640, 480}), 0.75);
  EXPECT_DOUBLE_EQ(SilhouetteIou(rect, bounds, {}, {640, 480}), 0.0);
}

TEST(ShapeSensorTest, KeypointsVerifyThePrintThroughAPlausibleHomography) {
  // A face with plenty of corners, seen as a larger quadrilateral.
  cv::Mat face(100, 150, CV_8UC1, cv::Scalar(170));
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> x(5, 140), y(5, 90), s(3, 9);
  for (int i = 0; i < 40; ++i) cv::rectangle(face, cv::Rect(x(rng), y(rng), s(rng), s(rng)), cv::Scalar(i % 2 ? 30 : 250), cv::FILLED);
  cv::Mat big;
  cv::resize(face, big, {}, 2, 2, cv::INTER_NEAREST);
  const ShapeSensor sensor(std::vector<cv::Mat>{big});
  const std::array<cv::Point2d, 4> quad = {cv::Point2d(150, 120), cv::Point2d(460, 150), cv::Point2d(450, 360),
                                           cv::Point2d(140, 330)};
  const cv::Mat seen = Seen(face, quad);
  std::vector<cv::Point2f> q = {quad[0], quad[1], quad[2], quad[3]};
  const double area = cv::contourArea(q);
  const cv::Rect around = cv::boundingRect(q);
  EXPECT_GE(sensor.Inliers(sensor.Prepare(seen), around, area), 12);
  // The same keypoints would need a face four times larger than the fitted one: not plausible.
  EXPECT_EQ(sensor.Inliers(sensor.Prepare(seen), around, area / 4), 0);
  // A plain image has nothing to verify.
  EXPECT_EQ(sensor.Inliers(sensor.Prepare(cv::Mat(480, 640, CV_8UC1, cv::Scalar(128))), around, area), 0);
}

TEST(LevelsTest, CutOffsAreLearnedFromTheSamplesQuantiles) {
  std::vector<double> present, absent;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> high(0.6, 1.0), low(0.0, 0.3);
  for (int i = 0; i < 1000; ++i) present.push_back(high(rng)), absent.push_back(i % 3 ? 0.0 : low(rng));
  const LevelThresholds t = LearnLevelThresholds(present, absent);
  EXPECT_NO_THROW(t.Validate("learned"));
  EXPECT_LT(t.unlikely, t.likely);
  EXPECT_LT(t.likely, t.found);
  EXPECT_EQ(Discretize(0.0, t), Level::kRejected);
  // Found lies between the classes: most present samples above it, almost no absent one.
  int present_found = 0, absent_found = 0;
  for (double v : present) present_found += Discretize(v, t) == Level::kFound;
  for (double v : absent) absent_found += Discretize(v, t) == Level::kFound;
  EXPECT_GT(present_found, 850);
  EXPECT_LE(absent_found, 5);
  // Other data, other cut-offs.
  for (double& v : present) v *= 0.5;
  EXPECT_LT(LearnLevelThresholds(present, absent).found, t.found);
  EXPECT_THROW(LearnLevelThresholds({}, absent), Error);
  EXPECT_THROW(LearnLevelThresholds(present, {}), Error);
}

TEST(LevelsTest, FoundFallsInTheValleyBetweenALookalikeClusterAndTheTarget) {
  // Present: the target's print (0.85-1.0), a few far views (0.25-0.35). Absent: empty regions (0) and
  // look-alikes scoring up to 0.33. Found must lie between the look-alikes and the print, not against
  // the last look-alike; Rejected keeps the zeros.
  std::vector<double> present, absent;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> print(0.85, 1.0), far(0.25, 0.35), lookalike(0.05, 0.33);
  for (int i = 0; i < 1000; ++i) {
    present.push_back(i % 20 ? print(rng) : far(rng));
    absent.push_back(i % 3 ? 0.0 : lookalike(rng));
  }
  const LevelThresholds t = LearnLevelThresholds(present, absent);
  EXPECT_GT(t.found, 0.40);
  EXPECT_LT(t.found, 0.80);
  EXPECT_GT(t.unlikely, 0.0);
  EXPECT_EQ(Discretize(0.0, t), Level::kRejected);
  EXPECT_EQ(Discretize(0.9, t), Level::kFound);
  EXPECT_NE(Discretize(0.3, t), Level::kFound);
  EXPECT_THROW(LearnLevelThresholds(present, absent, 0.0), Error);
}

TEST(EvidenceTest, PosteriorIsEquationFiveWithTheGivenPrior) {
  const Evidence e{0.8, 0.1};
  EXPECT_NEAR(e.Posterior(0.5), 0.8 / 0.9, 1e-12);
  EXPECT_NEAR(e.Posterior(0.1), 0.08 / (0.08 + 0.09), 1e-12);
  EXPECT_DOUBLE_EQ(Evidence{}.Posterior(0.3), 0.3);  // no information
  EXPECT_DOUBLE_EQ((Evidence{0, 0}).Posterior(0.3), 0.3);
  EXPECT_THROW(e.Posterior(1.5), Error);
}

}  // namespace
}  // namespace seeksim::detector::fusion
