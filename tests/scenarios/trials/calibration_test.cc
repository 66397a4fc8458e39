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
  const CalibrationReport r = Calibrate({present, absent}, 10, 0.0);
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
  EXPECT_DOUBLE_EQ(j.at("ece_footprint").get<double>(), r.ece);  // no catch margin: the same
  EXPECT_EQ(j.at("bins").size(), 10u);
  EXPECT_NE(FormatCalibration(r).find("expected calibration error"), std::string::npos);
}

// A box 2 cm beyond the edge of a region the detector called FOUND: within the catch margin (3 cm) it
// belongs to the region, as the detector and training judge it; against the bare footprint it does not.
TEST(CalibrationTest, ABoxInARegionsCatchmentIsHeldByIt) {
  GreenBoxTrial t;
  t.present = true;
  t.truth = Eigen::Vector3d(0.22, 0.0, 0.025);
  t.result.steps = {Look({0, 0}, 0.2, 1.0), Look({0.6, 0.6}, 0.2, 0.0)};
  const CalibrationReport r = Calibrate({t}, 10, 0.03);
  EXPECT_EQ(r.holding, 1);
  EXPECT_DOUBLE_EQ(r.ece, 0.0);
  EXPECT_DOUBLE_EQ(r.ece_footprint, 0.5);  // the FOUND look counts as wrong: 1 of 2 looks off by 1
  EXPECT_DOUBLE_EQ(r.brier_footprint, 0.5);
  EXPECT_DOUBLE_EQ(Calibrate({t}, 10, 0.01).ece, 0.5);  // 2 cm is beyond a 1 cm margin
}

TEST(CalibrationTest, APerfectForecasterHasNoCalibrationErrorAndBadBinsAreRefused) {
  GreenBoxTrial t;
  t.present = true;
  t.truth = Eigen::Vector3d(0, 0, 0);
  t.result.steps = {Look({0, 0}, 0.1, 1.0), Look({0.5, 0.5}, 0.1, 0.0)};
  const CalibrationReport r = Calibrate({t}, 5, 0.0);
  EXPECT_DOUBLE_EQ(r.ece, 0.0);
  EXPECT_DOUBLE_EQ(r.brier, 0.0);
  EXPECT_EQ(r.bins[4].looks, 1);  // a posterior of 1 falls in the last bin
  EXPECT_THROW(Calibrate({t}, 0, 0.0), Error);
  EXPECT_THROW(Calibrate({t}, 101, 0.0), Error);
  EXPECT_THROW(Calibrate({t}, 5, -0.01), Error);
}

}  // namespace
}  // namespace seeksim::scenarios
