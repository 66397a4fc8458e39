#include "scenarios/experiments/scorecard.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scenarios/experiments/experiment.h"
#include "sim/check.h"
#include "tests/support/error_of.h"

namespace seeksim::scenarios {
namespace {

TrialOutcome Outcome(bool present, bool success, int snapshots, std::optional<double> error_mm) {
  TrialOutcome t;
  t.present = present;
  t.success = success;
  t.snapshots = snapshots;
  t.error_mm = error_mm;
  t.wall_s = 0.5;
  return t;
}

TEST(ScorecardTest, CountsRatesAndOrderStatistics) {
  std::vector<TrialOutcome> trials = {Outcome(true, true, 4, 2.0), Outcome(true, true, 6, 4.0), Outcome(true, false, 9, 30.0),
                                      Outcome(false, true, 3, std::nullopt), Outcome(false, false, 5, std::nullopt)};
  trials[2].missed = 0;
  trials[4].false_positives = 1;
  trials[4].error = "the arm did not settle";
  const Scorecard s = ScoreTrials("demo", "green_box", 7, trials);
  EXPECT_EQ(s.trials, 5);
  EXPECT_EQ(s.present, 3);
  EXPECT_DOUBLE_EQ(s.success_rate, 0.6);
  EXPECT_EQ(s.false_positives, 1);
  EXPECT_EQ(s.trial_errors, 1);
  EXPECT_DOUBLE_EQ(s.snapshots_mean, 27.0 / 5);
  EXPECT_DOUBLE_EQ(s.snapshots_max, 9);
  EXPECT_DOUBLE_EQ(s.snapshots_present_median, 6);
  EXPECT_DOUBLE_EQ(s.snapshots_present_max, 9);
  EXPECT_DOUBLE_EQ(s.snapshots_absent_max, 5);
  EXPECT_DOUBLE_EQ(s.error_mm_median, 4.0);  // only trials with an error_mm count
  EXPECT_DOUBLE_EQ(s.error_mm_p95, 30.0);
  EXPECT_DOUBLE_EQ(s.wall_s_per_trial, 0.5);
  EXPECT_THROW(ScoreTrials("demo", "green_box", 7, {}), Error);
}

TEST(ScorecardTest, JsonRoundTripsAndAMissingFieldIsNamed) {
  const Scorecard s = ScoreTrials("demo", "detection", 3, {Outcome(true, true, 2, 1.5)});
  const Scorecard back = ScorecardFromJson(ScorecardJson(s), "point.json");
  EXPECT_EQ(ScorecardJson(back), ScorecardJson(s));
  nlohmann::json broken = ScorecardJson(s);
  broken.erase("success_rate");
  try {
    ScorecardFromJson(broken, "point.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("point.json"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("success_rate"));
  }
}

TEST(ExperimentOverridesTest, AFlagTheKindHasNoUseForIsNamed) {
  struct Toy {
    int trials = 1;
  };
  static const options::Schema<Toy> schema(
      {options::IntegerField<Toy>(options::Info("trials", "--trials", "trials").In({1, 10}), &Toy::trials)});
  Toy toy;
  ExperimentOverrides o;
  o.Set("--trials", "3");
  ApplyOverrides(o, {SettingsTarget(schema, toy)}, {}, "drawer_detection", "detection");
  EXPECT_EQ(toy.trials, 3);
  o.Set("--trials", "30");
  EXPECT_THAT(testing::ErrorOf([&] { ApplyOverrides(o, {SettingsTarget(schema, toy)}, {}, "drawer_detection", "detection"); }),
              ::testing::HasSubstr("--trials = 30 is outside [1, 10]"));
  o.settings.clear();
  o.policy = "lawnmower";
  EXPECT_THAT(testing::ErrorOf([&] { ApplyOverrides(o, {SettingsTarget(schema, toy)}, {}, "drawer_detection", "detection"); }),
              ::testing::HasSubstr("--policy does not apply to drawer_detection (kind detection: --trials)"));
  o.policy.reset();
  o.Set("--max-depth", "3");
  EXPECT_THAT(testing::ErrorOf([&] { ApplyOverrides(o, {SettingsTarget(schema, toy)}, {"--noise"}, "drawer_detection", "detection"); }),
              ::testing::HasSubstr("--max-depth does not apply to drawer_detection (kind detection: --trials, --noise)"));
}

}  // namespace
}  // namespace seeksim::scenarios
