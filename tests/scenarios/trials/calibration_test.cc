// `seeksim calibration`'s arithmetic on hand-made looks: the reliability bins, ECE and Brier score,
// and the looks that forecast nothing left out.

#include "scenarios/trials/calibration.h"

#include <gtest/gtest.h>

#include "sim/check.h"

namespace seeksim::scenarios {
namespace {

planner::SearchStep Look(Eigen::Vector2d centre, double half, double p,
                         planner::RegionOutcome outcome = planner::RegionOutcome::kLikely, bool read = true) {
  planner::SearchStep s;
  s.region.centre = centre;
  s.region.half = Eigen::Vector2d(half, half);
  s.probability = p;
  s.outcome = outcome;
  if (read) s.scores = detector::fusion::SensorScores{};
  return s;
}

TEST(CalibrationTest, BinsPosteriorsAgainstWhetherTheLookedAtRegionHeldTheBox) {
  GreenBoxTrial present;
  present.present = true;
  present.truth = Eigen::Vector3d(0.1, 0.1, 0.3);
  present.result.steps = {Look({0.1, 0.1}, 0.2, 0.95), Look({-0.3, -0.3}, 0.2, 0.05),
                          Look({0.1, 0.1}, 0.2, 0.0, planner::RegionOutcome::kUnreachable),  // no look taken
                          Look({0.1, 0.1}, 0.2, 0.7, planner::RegionOutcome::kUnknown, false)};  // frame lost
  GreenBoxTrial absent;  // no box: every look's region is empty, whatever its posterior
  absent.result.steps = {Look({0.1, 0.1}, 0.2, 0.15), Look({0.1, 0.1}, 0.2, 0.95)};
  const CalibrationReport r = Calibrate({present, absent}, 10);
  EXPECT_EQ(r.trials, 2);
  EXPECT_EQ(r.looks, 4);
  EXPECT_EQ(r.holding, 1);
  ASSERT_EQ(r.bins.size(), 10u);
  EXPECT_EQ(r.bins[9].looks, 2);  // 0.95 twice: once at the box, once not
  EXPECT_DOUBLE_EQ(r.bins[9].mean_posterior, 0.95);
  EXPECT_DOUBLE_EQ(r.bins[9].observed, 0.5);
  EXPECT_EQ(r.bins[0].looks, 1);
  EXPECT_EQ(r.bins[1].looks, 1);
  // ECE: bins 0 (0.05 vs 0), 1 (0.15 vs 0) and 9 (0.95 vs 0.5), weighted 1/4, 1/4, 2/4.
  EXPECT_NEAR(r.ece, 0.25 * 0.05 + 0.25 * 0.15 + 0.5 * 0.45, 1e-12);
  EXPECT_NEAR(r.brier, (0.05 * 0.05 + 0.05 * 0.05 + 0.15 * 0.15 + 0.95 * 0.95) / 4, 1e-12);
  const nlohmann::json j = CalibrationJson(r);
  EXPECT_DOUBLE_EQ(j.at("ece").get<double>(), r.ece);
  EXPECT_EQ(j.at("bins").size(), 10u);
  EXPECT_NE(FormatCalibration(r).find("expected calibration error"), std::string::npos);
}

TEST(CalibrationTest, APerfectForecasterHasNoCalibrationErrorAndBadBinsAreRefused) {
  GreenBoxTrial t;
  t.present = true;
  t.truth = Eigen::Vector3d(0, 0, 0);
  t.result.steps = {Look({0, 0}, 0.1, 1.0), Look({0.5, 0.5}, 0.1, 0.0)};
  const CalibrationReport r = Calibrate({t}, 5);
  EXPECT_DOUBLE_EQ(r.ece, 0.0);
  EXPECT_DOUBLE_EQ(r.brier, 0.0);
  EXPECT_EQ(r.bins[4].looks, 1);  // a posterior of 1 falls in the last bin
  EXPECT_THROW(Calibrate({t}, 0), Error);
  EXPECT_THROW(Calibrate({t}, 101), Error);
}

}  // namespace
}  // namespace seeksim::scenarios
