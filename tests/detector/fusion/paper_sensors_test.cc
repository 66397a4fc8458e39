// The paper profile's sensors (issue 38) on hand-made images with known answers: a printed box, a box
// printed otherwise, a plain box, a tin of the same green and the bare floor. The SVM's thresholds
// separate the training pixels; equation 4's density tells the box from the floor; Algorithm 3 keeps
// the box's top and drops the tin and a small square, and finds a box whose side face shows; SIFT's good matches and the sum of squared
// differences score the box's print above the others.

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

#include "detector/fusion/colour_sensor.h"
#include "detector/fusion/paper_background.h"
#include "detector/fusion/paper_candidates.h"
#include "detector/fusion/paper_colour.h"
#include "detector/fusion/paper_shape.h"
#include "detector/fusion/paper_texture.h"
#include "sim/check.h"

namespace seeksim::detector::fusion {
namespace {

const cv::Scalar kGreen(40, 170, 60), kBeige(205, 190, 160);

// A beige floor with a little grain (RGB, 640 x 480).
cv::Mat Floor(int seed) {
  cv::Mat grain(480, 640, CV_16SC3);
  cv::RNG rng(static_cast<std::uint64_t>(seed) + 1);
  rng.fill(grain, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(4));
  cv::Mat floor(480, 640, CV_16SC3, kBeige), out;
  cv::Mat(floor + grain).convertTo(out, CV_8UC3);
  return out;
}

// A box's top face, 150 x 100: green (or `base`) with a dark print (a word, rings and a bar), or plain.
cv::Mat Face(const std::string& word, int seed, const cv::Scalar& base = kGreen) {
  cv::Mat f(100, 150, CV_8UC3, base);
  if (word.empty()) return f;
  cv::putText(f, word, {14, 48}, cv::FONT_HERSHEY_DUPLEX, 1.1, cv::Scalar(20, 40, 20), 3, cv::LINE_AA);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> x(25, 125), y(62, 80), r(5, 9);
  for (int i = 0; i < 5; ++i) cv::circle(f, {x(rng), y(rng)}, r(rng), cv::Scalar(230, 230, 120), 2, cv::LINE_AA);
  cv::rectangle(f, {20, 86}, {130, 90}, cv::Scalar(200, 40, 40), cv::FILLED);
  return f;
}

cv::Mat Grey(const cv::Mat& rgb) {
  cv::Mat g;
  cv::cvtColor(rgb, g, cv::COLOR_RGB2GRAY);
  return g;
}

// `face` pasted onto `image` centred at `centre`, turned by `degrees` and scaled by `scale`; `mask`
// (when given) gets the face's pixels.
void Paste(cv::Mat& image, const cv::Mat& face, cv::Point2f centre, double degrees, double scale, cv::Mat* mask = nullptr) {
  cv::Mat A = cv::getRotationMatrix2D(cv::Point2f(face.cols / 2.0f, face.rows / 2.0f), degrees, scale);
  A.at<double>(0, 2) += centre.x - face.cols / 2.0;
  A.at<double>(1, 2) += centre.y - face.rows / 2.0;
  cv::Mat warped, inside;
  cv::warpAffine(face, warped, A, image.size(), cv::INTER_LINEAR);
  cv::warpAffine(cv::Mat(face.size(), CV_8UC1, cv::Scalar(255)), inside, A, image.size(), cv::INTER_NEAREST);
  warped.copyTo(image, inside);
  if (mask) cv::bitwise_or(*mask, inside, *mask);
}

TEST(PaperColourTest, TheSvmsThresholdsSeparateTheBoxFromTheFloor) {
  // Each mask is the box's face grown by 4 px: a band of floor labelled as box, as a loose mask's
  // outline is.
  std::vector<cv::Mat> images, masks;
  for (int i = 0; i < 3; ++i) {
    cv::Mat image = Floor(i), mask = cv::Mat::zeros(480, 640, CV_8UC1);
    Paste(image, Face("SEEK", i), {200.0f + 100 * i, 240}, 20.0 * i, 1.0 + 0.2 * i, &mask);
    cv::dilate(mask, mask, cv::getStructuringElement(cv::MORPH_ELLIPSE, {9, 9}));
    images.push_back(image);
    masks.push_back(mask);
  }
  const PaperColourModel m = LearnPaperColour(images, masks, 7);
  EXPECT_GT(m.training_accuracy, 0.9);
  EXPECT_GT(m.accepted_fraction, 0.7);
  EXPECT_LT(m.accepted_fraction, 0.97);  // the band of floor is not accepted
  EXPECT_GT(m.support_vectors, 0);
  // The box's green passes and the floor's beige does not, though the masks call some of it box;
  // percentiles of every masked pixel (seeksim's learner) take the beige in.
  const cv::Mat green(1, 1, CV_8UC3, kGreen), beige(1, 1, CV_8UC3, kBeige);
  EXPECT_EQ(ColourMask(green, m.bounds).at<unsigned char>(0), 255);
  EXPECT_EQ(ColourMask(beige, m.bounds).at<unsigned char>(0), 0);
  EXPECT_EQ(ColourMask(beige, LearnHsvBounds(images, masks)).at<unsigned char>(0), 255);
  // On a new frame: most of the box's pixels and almost none of the floor's.
  cv::Mat image = Floor(9), mask = cv::Mat::zeros(480, 640, CV_8UC1);
  Paste(image, Face("SEEK", 9), {320, 240}, 35, 1.1, &mask);
  const cv::Mat passed = ColourMask(image, m.bounds);
  cv::Mat on_box, on_floor;
  cv::bitwise_and(passed, mask, on_box);
  cv::bitwise_and(passed, ~mask, on_floor);
  EXPECT_GT(cv::countNonZero(on_box), 0.7 * cv::countNonZero(mask));
  EXPECT_LT(cv::countNonZero(on_floor), 0.001 * 640 * 480);
  // Deterministic from its seed.
  const PaperColourModel again = LearnPaperColour(images, masks, 7);
  EXPECT_EQ(again.bounds.lower, m.bounds.lower);
  EXPECT_EQ(again.bounds.upper, m.bounds.upper);
}

TEST(PaperColourTest, BadTrainingSetsAreRefused) {
  const cv::Mat image = Floor(1);
  EXPECT_THROW(LearnPaperColour({image}, {cv::Mat::zeros(480, 640, CV_8UC1)}, 1), Error);        // no target
  EXPECT_THROW(LearnPaperColour({image}, {cv::Mat(480, 640, CV_8UC1, cv::Scalar(255))}, 1), Error);  // no background
  EXPECT_THROW(LearnPaperColour({image}, {}, 1), Error);
  EXPECT_THROW(LearnPaperColour({image}, {cv::Mat::zeros(10, 10, CV_8UC1)}, 1), Error);
  PaperColourOptions o;
  o.gamma = -1;
  EXPECT_THROW(o.Validate(), Error);
}

TEST(PaperBackgroundTest, EquationFoursDensityTellsTheBoxFromTheFloor) {
  const PaperBackground background = PaperBackground::Train({Floor(11), Floor(12)});
  EXPECT_GT(background.LogDensity(cv::Vec3b(205, 190, 160)), background.log_threshold());  // the floor's beige
  EXPECT_LT(background.LogDensity(cv::Vec3b(40, 170, 60)), background.log_threshold());    // the box's green
  cv::Mat image = Floor(13), mask = cv::Mat::zeros(480, 640, CV_8UC1);
  Paste(image, Face("SEEK", 2), {300, 220}, 30, 1.0, &mask);
  const cv::Mat foreground = background.Foreground(image);
  cv::Mat on_box, on_floor;
  cv::bitwise_and(foreground, mask, on_box);
  cv::bitwise_and(foreground, ~mask, on_floor);
  EXPECT_GT(cv::countNonZero(on_box), 0.95 * cv::countNonZero(mask));
  EXPECT_LT(cv::countNonZero(on_floor), 0.002 * 640 * 480);
  EXPECT_THROW(PaperBackground::Train({}), Error);
  EXPECT_THROW(background.Foreground(cv::Mat()), Error);
}

TEST(PaperCandidatesTest, AlgorithmThreeKeepsTheBoxTopAndDropsATinAndASmallSquare) {
  cv::Mat image = Floor(3);
  Paste(image, Face("SEEK", 3), {220, 200}, 25, 1.0);
  cv::circle(image, {470, 300}, 62, kGreen, cv::FILLED, cv::LINE_AA);                          // a tin's top, the box's area
  cv::rectangle(image, {80, 380}, {110, 410}, cv::Scalar(90, 60, 40), cv::FILLED);             // a small square
  const std::vector<PaperCandidate> found = FindPaperCandidates(image, 150 * 100);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].centre.x, 220, 3);
  EXPECT_NEAR(found[0].centre.y, 200, 3);
  EXPECT_NEAR(found[0].area_px, 150 * 100, 0.08 * 150 * 100);
  EXPECT_EQ(found[0].corners.size(), 4u);
  // The bare floor has none; nor has an image whose box is far smaller than expected.
  EXPECT_TRUE(FindPaperCandidates(Floor(4), 150 * 100).empty());
  EXPECT_TRUE(FindPaperCandidates(image, 10 * 150 * 100).empty());
  EXPECT_THROW(FindPaperCandidates(cv::Mat(), 100), Error);
  EXPECT_THROW(FindPaperCandidates(image, 0), Error);
}

// A box seen off the camera's axis: its top face and, beside its long side, a dark side face. Lines 8
// to 15 alone keep the outer outline, side face and all (its area far above the top's); the defaults
// keep the top face's own contour first, and drop the outline around it.
TEST(PaperCandidatesTest, ABoxWithASideFaceInViewGivesItsTopFaceFirst) {
  cv::Mat image = Floor(5);
  const std::vector<cv::Point> side = {{245, 190}, {395, 190}, {425, 145}, {275, 145}};
  cv::fillConvexPoly(image, side, cv::Scalar(20, 60, 25), cv::LINE_AA);
  Paste(image, Face("SEEK", 3), {320, 240}, 0, 1.0);
  const double top = 150 * 100;
  const std::vector<PaperCandidate> literal = FindPaperCandidates(image, top, PaperCandidateOptions::Literal());
  ASSERT_EQ(literal.size(), 1u);
  EXPECT_GT(literal[0].area_px, 1.3 * top);
  const std::vector<PaperCandidate> found = FindPaperCandidates(image, top);
  ASSERT_FALSE(found.empty());
  EXPECT_NEAR(found[0].centre.x, 320, 3);
  EXPECT_NEAR(found[0].centre.y, 240, 3);
  EXPECT_NEAR(found[0].area_px, top, 0.05 * top);
  for (std::size_t i = 1; i < found.size(); ++i) {  // the outline around the top face is dropped
    EXPECT_LT(cv::pointPolygonTest(found[0].corners, found[i].centre, false), 0) << found[i].centre;
  }
  PaperCandidateOptions bad;
  bad.close_px = -1;
  EXPECT_THROW(FindPaperCandidates(image, top, bad), Error);
  bad = {};
  bad.min_rect_fill = 1.5;
  EXPECT_THROW(FindPaperCandidates(image, top, bad), Error);
}

TEST(PaperShapeTest, TheBoxsPrintHasTheMostGoodMatches) {
  const PaperShapeSensor sensor(std::vector<cv::Mat>{Grey(Face("SEEK", 1))});
  auto score = [&](const cv::Mat& face) {
    cv::Mat image = Floor(5);
    Paste(image, face, {320, 240}, 15, 1.3);
    return sensor.Score(Grey(image), cv::Rect(200, 150, 240, 180));
  };
  const double box = score(Face("SEEK", 1)), other = score(Face("TEA!", 8)), plain = score(Face("", 0));
  EXPECT_GT(box, 0.3);
  EXPECT_LT(other, 0.6 * box);
  EXPECT_LT(plain, 0.6 * box);
  EXPECT_EQ(sensor.Score(Grey(Floor(6)), cv::Rect(1000, 1000, 50, 50)), 0);  // outside the image
}

TEST(PaperTextureTest, TheSumOfSquaredDifferencesScoresTheBoxsPrintHighestAtAnyTurn) {
  const PaperTextureSensor sensor(std::vector<cv::Mat>{Grey(Face("SEEK", 1))});
  auto score = [&](const cv::Mat& face, double degrees) {
    cv::Mat image = Floor(7);
    Paste(image, face, {300, 260}, degrees, 1.2);
    return sensor.Score(Grey(image), cv::RotatedRect({300, 260}, {180, 120}, static_cast<float>(-degrees)));
  };
  for (double degrees : {0.0, 25.0, 100.0, 200.0}) {
    const double box = score(Face("SEEK", 1), degrees), other = score(Face("TEA!", 8), degrees), plain = score(Face("", 0), degrees);
    EXPECT_GT(box, 0.9) << degrees;
    EXPECT_GT(box, other + 0.05) << degrees;
    EXPECT_GT(box, plain + 0.05) << degrees;
    // The bare floor matches the print worse than the box does.
    EXPECT_LT(sensor.Score(Grey(Floor(8)), cv::RotatedRect({300, 260}, {180, 120}, static_cast<float>(-degrees))), box - 0.1);
  }
  EXPECT_EQ(sensor.Score(Grey(Floor(8)), cv::RotatedRect({300, 260}, {180, 1}, 0)), 0);
  EXPECT_THROW(sensor.Score(Grey(Floor(8)), cv::RotatedRect({NAN, 260}, {180, 120}, 0)), Error);
  EXPECT_THROW(sensor.Score(cv::Mat(), cv::RotatedRect({300, 260}, {180, 120}, 0)), Error);
  EXPECT_THROW(sensor.Score(Floor(8), cv::RotatedRect({300, 260}, {180, 120}, 0)), Error);  // colour against grey templates
}

TEST(PaperTextureTest, InColourTheSamePrintOnAnotherHueOfTheSameGreyScoresLower) {
  const cv::Scalar red_of_greens_grey(190, 90, 90);  // luminance 120, the green's 119
  const cv::RotatedRect face({300, 260}, {180, 120}, -30);
  auto score = [&](const PaperTextureSensor& sensor, const cv::Mat& box, bool grey) {
    cv::Mat image = Floor(9);
    Paste(image, box, {300, 260}, 30, 1.2);
    return sensor.Score(grey ? Grey(image) : image, face);
  };
  const PaperTextureSensor in_grey(std::vector<cv::Mat>{Grey(Face("SEEK", 1))}), in_colour(std::vector<cv::Mat>{Face("SEEK", 1)});
  const cv::Mat box = Face("SEEK", 1), red = Face("SEEK", 1, red_of_greens_grey);
  EXPECT_GT(score(in_grey, red, true), score(in_grey, box, true) - 0.02);  // grey cannot tell them apart
  EXPECT_GT(score(in_colour, box, false), 0.9);
  EXPECT_LT(score(in_colour, red, false), score(in_colour, box, false) - 0.1);
  EXPECT_THROW(PaperTextureSensor(std::vector<cv::Mat>{Face("SEEK", 1), Grey(Face("SEEK", 2))}), Error);  // one type
}

}  // namespace
}  // namespace seeksim::detector::fusion
