// The ROC rerun (Figure 10): its area and distinct points, and on the same seeded trials a lower
// MaxProbValue never lowers the false-positive rate.

#include "scenarios/trials/roc.h"

#include <gtest/gtest.h>

#include <sstream>

#include "tests/support/green_box_test_model.h"

namespace seeksim::scenarios {
namespace {

TEST(RocTest, TheAreaIsTheTruePositivesIntegratedOverTheFalsePositivesWhereThereIsACurve) {
  // One point, or one point repeated, draws no curve.
  EXPECT_FALSE(RocArea({{0.9, 0.0, 0.0, 5}}).has_value());
  EXPECT_FALSE(RocArea({{0.5, 0.0, 0.0, 5}, {0.9, 0.0, 0.0, 5}}).has_value());
  EXPECT_EQ(DistinctRocPoints({{0.5, 0.0, 0.0, 5}, {0.9, 0.0, 0.0, 5}}), 1);
  // A perfect and a chance classifier.
  EXPECT_NEAR(*RocArea({{0.5, 0.0, 0.0, 5}, {0.9, 0.0, 0.5, 5}}), 1.0 - 0.0, 1e-12);  // (0, 1) and (0, 0.5): TPR 1 at FP 0
  EXPECT_NEAR(*RocArea({{0.5, 0.5, 0.5, 5}, {0.9, 0.25, 0.75, 5}}), 0.5, 1e-12);    // on the diagonal
  // (0.2, TPR 0.6) and (0.5, TPR 0.9): 0.2*0.3 + 0.3*0.75 + 0.5*0.95.
  EXPECT_NEAR(*RocArea({{0.5, 0.5, 0.1, 5}, {0.9, 0.2, 0.4, 5}}), 0.06 + 0.225 + 0.475, 1e-12);
  EXPECT_EQ(DistinctRocPoints({{0.5, 0.5, 0.1, 5}, {0.9, 0.2, 0.4, 5}}), 2);
}

TEST(RocTest, ALowerMaxProbValueNeverLowersTheFalsePositiveRate) {
  GreenBoxTrialOptions o = LoadGreenBoxScenario("green_box_lookalikes");
  o.model_dir = testing::GreenBoxTestModel();
  o.trials = 6;
  o.absent_rate = 0.5;
  std::ostringstream log;
  const std::vector<RocPoint> roc = RerunRoc(o, {0.3, 0.9, 0.999}, log);
  ASSERT_EQ(roc.size(), 3u);
  for (size_t i = 1; i < roc.size(); ++i) {
    EXPECT_LE(roc[i].false_positive_rate, roc[i - 1].false_positive_rate) << log.str();
    EXPECT_GE(roc[i].threshold, roc[i - 1].threshold);
  }
}

}  // namespace
}  // namespace seeksim::scenarios
