// The fusion's sensors on hand-made images: the texture sensor on rectified faces, the shape
// sensor's silhouette overlap and keypoint verification, and the discretization's learned cut-offs.

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "detector/fusion/background_model.h"
#include "detector/fusion/box_pose_fit.h"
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
  EXPECT_GT(sensor.Score(Seen(box, kQuad), kQuad).value(), 0.8);
  // Half a turn is the same box.
  const std::array<cv::Point2d, 4> turned = {kQuad[2], kQuad[3], kQuad[0], kQuad[1]};
  EXPECT_GT(sensor.Score(Seen(box, kQuad), turned).value(), 0.8);
  EXPECT_LT(sensor.Score(Seen(PrintedFace("TEA!", 9), kQuad), kQuad).value(), 0.5);
  EXPECT_LT(sensor.Score(Seen(cv::Mat(100, 150, CV_8UC1, cv::Scalar(120)), kQuad), kQuad).value(), 0.1);
  // Scoring does not change the sensor (its templates are shared, never blurred in place).
  const double again = sensor.Score(Seen(box, kQuad), kQuad).value();
  for (int i = 0; i < 5; ++i) sensor.Score(Seen(box, {kQuad[0] * 0.5, kQuad[1] * 0.5, kQuad[2] * 0.5, kQuad[3] * 0.5}), kQuad).value();
  EXPECT_DOUBLE_EQ(sensor.Score(Seen(box, kQuad), kQuad).value(), again);
}

TEST(TextureSensorTest, APartlyHiddenFaceIsJudgedByThePrintThatShows) {
  // A grey board over 45% of the face: over the whole face the correlation drops; over the visible
  // part (the blob's mask) the box's print still scores high and another print still low.
  const cv::Mat box = PrintedFace("SEEK", 1);
  const TextureSensor sensor(std::vector<cv::Mat>{box});
  const auto hide = [](cv::Mat image) {
    cv::rectangle(image, {0, 0}, {290, 479}, cv::Scalar(130), cv::FILLED);
    return image;
  };
  cv::Mat visible = cv::Mat::zeros(480, 640, CV_8UC1);
  std::vector<cv::Point> quad;
  for (const cv::Point2d& c : kQuad) quad.emplace_back(cvRound(c.x), cvRound(c.y));
  cv::fillConvexPoly(visible, quad, cv::Scalar(255));
  visible(cv::Rect(0, 0, 291, 480)).setTo(0);
  const cv::Mat seen = hide(Seen(box, kQuad));
  EXPECT_GT(sensor.Score(seen, kQuad, visible).value(), 0.8);
  EXPECT_LT(sensor.Score(seen, kQuad).value(), sensor.Score(seen, kQuad, visible).value() - 0.1);
  EXPECT_LT(sensor.Score(hide(Seen(PrintedFace("TEA!", 9), kQuad)), kQuad, visible).value(), 0.5);
  // Too little of the face showing gives no reading: no print to judge is not a wrong print.
  cv::Mat sliver = visible.clone();
  sliver(cv::Rect(0, 0, 400, 480)).setTo(0);
  EXPECT_FALSE(sensor.Score(seen, kQuad, sliver).has_value());
  EXPECT_THROW(sensor.Score(seen, kQuad, cv::Mat(10, 10, CV_8UC1)), Error);
}

TEST(TextureSensorTest, BadTemplatesAndImagesAreErrors) {
  EXPECT_THROW(TextureSensor(std::vector<cv::Mat>{}), Error);
  EXPECT_THROW(TextureSensor(std::vector<cv::Mat>{cv::Mat(10, 10, CV_8UC1)}), Error);
  const TextureSensor sensor(std::vector<cv::Mat>{PrintedFace("SEEK", 1)});
  EXPECT_THROW(sensor.Score(cv::Mat(), kQuad), Error);
}

// A floor of a greyish red-brown (its hue near 0, where OpenCV's hue wraps to 179) with per-pixel
// colour noise, and, when asked, a light grey board and a green box on it.
cv::Mat Floor(std::mt19937& rng, bool objects, double light = 1.0) {
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(112, 100, 98) * light);
  if (objects) {
    cv::rectangle(image, {20, 20}, {120, 100}, cv::Scalar(185, 185, 190), cv::FILLED);
    cv::rectangle(image, {200, 140}, {260, 180}, cv::Scalar(60, 170, 70), cv::FILLED);
  }
  cv::Mat noise(image.size(), CV_16SC3);
  cv::randn(noise, 0, 4);
  rng();  // cv::randn draws from OpenCV's generator, seeded below
  cv::Mat out;
  image.convertTo(out, CV_16SC3);
  out += noise;
  out.convertTo(out, CV_8UC3);
  return out;
}

TEST(BackgroundModelTest, ANoisyGreyFloorIsBackgroundAndObjectsOnItAreNot) {
  std::mt19937 rng(3);
  cv::theRNG().state = 3;
  std::vector<cv::Mat> empty;
  for (double light : {0.6, 1.0, 1.4}) empty.push_back(Floor(rng, false, light));
  const BackgroundModel model = BackgroundModel::Train(empty);
  // A fresh noisy frame of the floor: the noise swings a greyish pixel's hue across the wrap, which
  // the HSV cone does not mind.
  for (double light : {0.6, 1.0, 1.4}) {
    const cv::Mat floor = model.Foreground(Floor(rng, false, light));
    EXPECT_LT(cv::countNonZero(floor), 0.005 * floor.total()) << "light " << light;
  }
  const cv::Mat scene = model.Foreground(Floor(rng, true));
  EXPECT_GT(cv::countNonZero(scene(cv::Rect(25, 25, 90, 70))), 0.95 * 90 * 70);    // the board
  EXPECT_GT(cv::countNonZero(scene(cv::Rect(205, 145, 50, 30))), 0.95 * 50 * 30);  // the box
  EXPECT_LT(cv::countNonZero(scene(cv::Rect(130, 0, 60, 240))), 0.005 * 60 * 240);
  // Its JSON gives the same model back.
  const BackgroundModel again = BackgroundModel::FromJson(model.ToJson(), "test");
  const cv::Mat frame = Floor(rng, true);
  EXPECT_EQ(cv::countNonZero(again.Foreground(frame) != model.Foreground(frame)), 0);
  EXPECT_THROW(BackgroundModel::Train({}), Error);
}

// Blobs within kBounds of a 640 x 480 image, against the box silhouette kBox: the box's own blob,
// its right half (the left half hidden), and a tin's disc of `radius` px.
const cv::Rect kBounds(100, 100, 150, 100);
const std::vector<cv::Point2d> kBox = {{115, 120}, {234, 120}, {234, 179}, {115, 179}};
cv::Mat BoxBlob() {
  cv::Mat rect = cv::Mat::zeros(100, 150, CV_8UC1);
  cv::rectangle(rect, {15, 20}, {134, 79}, cv::Scalar(255), cv::FILLED);
  return rect;
}
cv::Mat RightHalf() {
  cv::Mat right = BoxBlob();
  right(cv::Rect(0, 0, 75, 100)).setTo(0);
  return right;
}
cv::Mat Disc(int radius) {
  cv::Mat disc = cv::Mat::zeros(100, 150, CV_8UC1);
  cv::circle(disc, {75, 50}, radius, cv::Scalar(255), cv::FILLED);
  return disc;
}

TEST(ShapeSensorTest, SilhouetteOverlapSeparatesABoxFromARoundTin) {
  const cv::Mat rect = BoxBlob(), disc = Disc(45), right = RightHalf();
  const cv::Rect& bounds = kBounds;
  const std::vector<cv::Point2d>& box = kBox;
  EXPECT_GT(SilhouetteIou(rect, bounds, box, {640, 480}), 0.95);
  EXPECT_LT(SilhouetteIou(disc, bounds, box, {640, 480}), 0.75);
  EXPECT_DOUBLE_EQ(SilhouetteIou(rect, bounds, {}, {640, 480}), 0.0);
  // A board in front of the box's left half: the blob is its right half. What the board covers is
  // left out of the union; the same half blob with nothing seen in front is a poor match.
  cv::Mat hidden = cv::Mat::zeros(480, 640, CV_8UC1);
  hidden(cv::Rect(60, 60, 115, 200)).setTo(255);
  EXPECT_GT(SilhouetteIou(right, bounds, box, {640, 480}, hidden), 0.95);
  EXPECT_LT(SilhouetteIou(right, bounds, box, {640, 480}), 0.6);
  EXPECT_THROW(SilhouetteIou(right, bounds, box, {640, 480}, cv::Mat(10, 10, CV_8UC1)), Error);
}

// The outline of a mask within `bounds` (BlobOutline), in image pixels.
std::vector<cv::Point2d> OutlineOf(const cv::Mat& mask, const cv::Rect& bounds) {
  std::vector<cv::Point2d> outline = BlobOutline(mask);
  for (cv::Point2d& p : outline) p += cv::Point2d(bounds.tl());
  return outline;
}

TEST(ShapeSensorTest, SupportHoldsForAHalfHiddenBoxAndNotForATin) {
  // Half the box hidden by something the colour camera cannot tell from the floor: nothing marks
  // it, the IoU drops, but the three edges that show still run along the silhouette. A tin inside
  // the same silhouette touches it only where it is tangent.
  const cv::Mat rect = BoxBlob(), disc = Disc(30), right = RightHalf();
  const cv::Rect& bounds = kBounds;
  const std::vector<cv::Point2d>& box = kBox;
  EXPECT_GT(SilhouetteSupport(OutlineOf(rect, bounds), box, {640, 480}, 2.0), 0.95);
  const double half = SilhouetteSupport(OutlineOf(right, bounds), box, {640, 480}, 2.0);
  EXPECT_GT(half, 0.45);  // three sides of four show: 180 of its 360 px
  EXPECT_LT(half, 0.6);
  EXPECT_LT(SilhouetteIou(right, bounds, box, {640, 480}), 0.6);
  EXPECT_LT(SilhouetteSupport(OutlineOf(disc, bounds), box, {640, 480}, 2.0), 0.15);
  // The silhouette's boundary out of the image is not counted against it.
  const std::vector<cv::Point2d> past_edge = {{-60, 120}, {59, 120}, {59, 179}, {-60, 179}};
  cv::Mat cut = cv::Mat::zeros(100, 150, CV_8UC1);
  cv::rectangle(cut, {0, 20}, {59, 79}, cv::Scalar(255), cv::FILLED);
  EXPECT_GT(SilhouetteSupport(OutlineOf(cut, cv::Rect(0, 100, 150, 100)), past_edge, {640, 480}, 2.0), 0.9);
  EXPECT_DOUBLE_EQ(SilhouetteSupport({}, box, {640, 480}, 2.0), 0.0);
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
  const ShapeSensor::Prepared keypoints = sensor.Prepare(seen);
  const int all = sensor.Inliers(keypoints, around, area);
  EXPECT_GE(all, 12);
  // Stopping at enough inliers changes the count only above `enough`, and the same face twice gives
  // the same count (the second is not fitted: it cannot have more).
  EXPECT_GE(sensor.Inliers(keypoints, around, area, 12), 12);
  EXPECT_EQ(sensor.Inliers(keypoints, around, area, all + 1), all);
  EXPECT_EQ(ShapeSensor(std::vector<cv::Mat>{big, big}).Inliers(keypoints, around, area), all);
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

TEST(LevelsTest, FoundHoldsTheSurestScoresWhereNoScoreReachesTheValleysMiddle) {
  // The paper profile's shape sensor: every absent score 0, the present ones spread over (0, 0.3].
  // Splitting the present scores between Likely and Found tells nothing apart, so the middle of that
  // stretch (about 0.5) would leave Found empty; Found starts low instead and holds most of them.
  std::vector<double> present, absent(500, 0.0);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> spread(0.02, 0.3);
  for (int i = 0; i < 500; ++i) present.push_back(i % 5 ? spread(rng) : 0.0);
  const LevelThresholds t = LearnLevelThresholds(present, absent);
  EXPECT_NO_THROW(t.Validate("learned"));
  int found = 0;
  for (double v : present) found += Discretize(v, t) == Level::kFound;
  EXPECT_GT(found, 350);  // of the 400 present scores above 0
  for (double v : absent) EXPECT_EQ(Discretize(v, t), Level::kRejected);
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
