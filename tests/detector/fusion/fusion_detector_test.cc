#include "detector/fusion/fusion_detector.h"
#include "detector/fusion/seeksim_sensors.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"

namespace seeksim::detector::fusion {
namespace {

using ::testing::HasSubstr;

// A complete model.json of one template, as train-cpt writes it (schema 4).
nlohmann::json ValidModel() {
  const nlohmann::json level = {{"unlikely", 0.1}, {"likely", 0.3}, {"found", 0.6}};
  return {{"schema_version", 4},
          {"seed", 1},
          {"box", {{"length", 0.12}, {"width", 0.08}, {"height", 0.05}}},
          {"colour", {{"lower_hsv", {40, 80, 40}}, {"upper_hsv", {80, 255, 255}}}},
          {"background",
           {{"threshold_sigma", 3},
            {"open_px", 3},
            {"close_px", 5},
            {"components", {{{"weight", 1.0}, {"mean_cone", {20, 30, 100}}, {"covariance", {100, 0, 0, 0, 100, 0, 0, 0, 100}}}}}}},
          {"template_distance_m", 0.5},
          {"focal_px", 579.2},
          {"cpt", BayesNet(0.5, 1.0).ToJson()},
          {"thresholds", {{"colour", level}, {"shape", level}, {"texture", level}, {"view", {{"partial_below", 0.85}}}}},
          {"floor_z", 0.0},
          {"templates", {"template_0.png"}}};
}

class FusionModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "/fusion_model_test";
    std::filesystem::create_directories(dir_);
    cv::Mat face(100, 150, CV_8UC3);
    cv::randu(face, 0, 255);
    cv::imwrite(dir_ + "/template_0.png", face);
  }
  std::string ErrorOf(const nlohmann::json& j) const {
    try {
      FusionModel::Parse(j.dump(), dir_, "model.json");
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  }
  std::string dir_;
};

TEST_F(FusionModelTest, AValidModelLoads) {
  const FusionModel m = FusionModel::Parse(ValidModel().dump(), dir_, "model.json");
  EXPECT_DOUBLE_EQ(m.box.length, 0.12);
  EXPECT_EQ(m.templates_rgb.size(), 1u);
}

TEST_F(FusionModelTest, EachBadFieldIsNamed) {
  const std::vector<std::pair<std::function<void(nlohmann::json&)>, std::string>> cases = {
      {[](nlohmann::json& j) { j["box"]["length"] = 0; }, "model.json: box: field 'length' = 0 must be > 0"},
      {[](nlohmann::json& j) { j["box"]["width"] = -0.1; }, "model.json: box: field 'width' = -0.1 is outside [0, 10]"},
      {[](nlohmann::json& j) { j["focal_px"] = -5; }, "model.json: field 'focal_px' = -5 is outside"},
      {[](nlohmann::json& j) { j["template_distance_m"] = "far"; }, "field 'template_distance_m' = \"far\" is not a number"},
      {[](nlohmann::json& j) { j["colour"]["upper_hsv"][0] = 200; }, "model.json: colour: field 'upper_hsv[0]' = 200 is outside [0, 180]"},
      {[](nlohmann::json& j) { j["colour"]["lower_hsv"][1] = 255; j["colour"]["upper_hsv"][1] = 100; }, "exceeds upper_hsv[1]"},
      {[](nlohmann::json& j) { j["background"]["components"][0]["weight"] = -0.1; }, "background.components[0]: field 'weight' = -0.1"},
      {[](nlohmann::json& j) { j["background"]["components"][0]["weight"] = 0.5; }, "the components' weights sum to 0.5, not 1"},
      {[](nlohmann::json& j) { j["background"]["components"][0]["covariance"][0] = -100; }, "is not positive definite"},
      {[](nlohmann::json& j) { j["thresholds"]["shape"]["likely"] = 0.9; }, "thresholds.shape = {unlikely 0.1, likely 0.9, found 0.6} must be ordered"},
      {[](nlohmann::json& j) { j["seed"] = -1; }, "field 'seed' = -1 must be a whole number in [0, 18446744073709551615]"},
      {[](nlohmann::json& j) { j["seed"] = 1.5; }, "field 'seed' = 1.5 must be a whole number"},
      {[](nlohmann::json& j) { j["schema_version"] = 1; }, "field 'schema_version' = 1 is not 4"},
      {[](nlohmann::json& j) { j["extra"] = 1; }, "model.json: unknown field 'extra'"},
      {[](nlohmann::json& j) { j["templates"][0] = "../x.png"; }, "must be an image file name in the model directory"},
      {[](nlohmann::json& j) { j["templates"][0] = "missing.png"; }, "template image '"},
      {[](nlohmann::json& j) { j["cpt"]["prior_present"] = 2; }, "model.json: cpt: field 'prior_present' = 2 is outside [0, 1]"},
      {[](nlohmann::json& j) { j["thresholds"]["view"]["partial_below"] = 1.5; },
       "model.json: thresholds.view: field 'partial_below' = 1.5 is outside [0, 1]"},
      {[](nlohmann::json& j) { j["thresholds"].erase("view"); }, "model.json: thresholds: field 'view' is missing"},
      {[](nlohmann::json& j) { j["cpt"].erase("partial_view"); }, "model.json: cpt: field 'partial_view' is missing"},
      {[](nlohmann::json& j) { j["cpt"]["partial_view"]["sensors"]["shape"]["counts_absent"][2] = 3; },
       "cpt.partial_view.sensors.shape: field 'counts_absent' sums to 3, not the 0 samples the colour row counts"},
  };
  for (const auto& [edit, expected] : cases) {
    nlohmann::json j = ValidModel();
    edit(j);
    EXPECT_THAT(ErrorOf(j), HasSubstr(expected)) << j.dump();
  }
  try {
    FusionModel::Parse(R"({"seed": 1, "seed": 2})", dir_, "model.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("model.json: field 'seed' appears twice in one object"));
  }
}

TEST(VisibleFractionTest, ItIsTheShareOfTheWholeImagesPolygonThatShows) {
  // Against the polygon drawn over the whole image: polygons inside, across the image's edges and
  // wholly outside, over a random mask.
  cv::RNG rng(7);
  cv::Mat shown(120, 160, CV_8UC1);
  rng.fill(shown, cv::RNG::UNIFORM, 0, 2);
  shown *= 255;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<cv::Point2d> polygon;
    const cv::Point2d centre(rng.uniform(-40.0, 200.0), rng.uniform(-40.0, 160.0));
    for (int k = 0; k < 6; ++k) {
      const double angle = k * CV_PI / 3 + rng.uniform(0.0, 0.5), radius = rng.uniform(1.0, 60.0);
      polygon.push_back(centre + radius * cv::Point2d(std::cos(angle), std::sin(angle)));
    }
    std::vector<cv::Point> pixels;
    for (const cv::Point2d& q : polygon) pixels.emplace_back(cvRound(q.x), cvRound(q.y));
    cv::Mat inside = cv::Mat::zeros(shown.size(), CV_8UC1);
    cv::fillPoly(inside, std::vector<std::vector<cv::Point>>{pixels}, cv::Scalar(255));
    const int area = cv::countNonZero(inside);
    const double expected = area > 0 ? static_cast<double>(cv::countNonZero(inside & shown)) / area : 0.0;
    EXPECT_EQ(VisibleFraction(polygon, shown), expected) << "polygon " << trial;
  }
}

}  // namespace
}  // namespace seeksim::detector::fusion
