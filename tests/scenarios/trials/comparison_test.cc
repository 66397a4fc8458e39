// `seeksim compare`: a profile overrides only what its file writes, and every profile runs the same
// trials of a scenario (paired), closed loop.

#include "scenarios/trials/comparison.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "scenarios/trials/green_box_trials.h"
#include "sim/check.h"
#include "tests/support/cli_run.h"
#include "tests/support/green_box_test_model.h"

namespace seeksim::scenarios {
namespace {

using detector::fusion::DetectorProfile;
using ::testing::HasSubstr;

TEST(ComparisonTest, AProfileOverridesOnlyTheDetectorModelAndSearchFieldsItWrites) {
  const GreenBoxTrialOptions lookalikes = LoadGreenBoxScenario("green_box_lookalikes");
  const GreenBoxTrialOptions paper = WithProfile(lookalikes, "paper");
  EXPECT_EQ(paper.detector, DetectorProfile::kPaper);
  EXPECT_FALSE(paper.search.found_at_max_depth);
  EXPECT_FALSE(paper.search.confirm_on_approach);
  EXPECT_DOUBLE_EQ(paper.search.best_found_min_prob, 0.0);
  EXPECT_FALSE(paper.view.ordered_sensors);
  // The scenario's world, trials and seed stay.
  EXPECT_EQ(paper.lookalikes_max, lookalikes.lookalikes_max);
  EXPECT_EQ(paper.seed, lookalikes.seed);
  EXPECT_EQ(paper.trials, lookalikes.trials);
  EXPECT_EQ(paper.scenario, "green_box_lookalikes");
  // seeksim's profile on the paper's scenario gives seeksim's detector and search back.
  const GreenBoxTrialOptions seeksim = WithProfile(LoadGreenBoxScenario("st12_paper"), "seeksim");
  EXPECT_EQ(seeksim.detector, DetectorProfile::kSeeksim);
  EXPECT_TRUE(seeksim.search.found_at_max_depth);
  EXPECT_TRUE(seeksim.search.confirm_on_approach);
  EXPECT_TRUE(seeksim.view.ordered_sensors);
  // A file writing one field changes that field alone.
  const std::string file = testing::TempFile("profile_depth2.yaml", "kind: green_box\nsearch: {max_depth: 2}\n");
  const GreenBoxTrialOptions deep = WithProfile(paper, file);
  EXPECT_EQ(deep.search.max_depth, 2);
  EXPECT_EQ(deep.detector, DetectorProfile::kPaper);
  EXPECT_FALSE(deep.search.found_at_max_depth);
  EXPECT_EQ(ProfileLabel(file), "profile_depth2");
  EXPECT_EQ(ProfileLabel("paper"), "paper");
}

TEST(ComparisonTest, ABadProfileIsNamedBeforeAnyTrial) {
  std::ostringstream log;
  try {
    RunComparison({"st12_green_box"}, {"seeksim", "no_such_profile"}, 1, log);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("no_such_profile"));
  }
  const std::string bad = testing::TempFile("profile_bad.yaml", "kind: green_box\ndetector: cnn\n");
  try {
    RunComparison({"st12_green_box"}, {bad}, 1, log);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("field 'detector' = 'cnn'"));
  }
  const std::string crossed = testing::TempFile("profile_crossed.yaml", "kind: green_box\nsearch: {min_prob: 0.95}\n");
  EXPECT_THROW(RunComparison({"st12_green_box"}, {crossed}, 1, log), Error);  // 0.95 above st12's max_prob 0.9
  EXPECT_THROW(RunComparison({"drawer_detection"}, {"seeksim"}, 1, log), Error);  // not a green_box scenario
  EXPECT_TRUE(log.str().empty()) << log.str();  // nothing ran
}

TEST(ComparisonTest, AModelOfTheOtherProfileIsRefused) {
  // The test model is seeksim's; st12_paper runs the paper's sensors.
  GreenBoxTrialOptions o = LoadGreenBoxScenario("st12_paper");
  o.trials = 1;
  o.model_dir = testing::GreenBoxTestModel();
  std::ostringstream log;
  try {
    RunGreenBoxTrials(o, log);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("is a 'seeksim' detector, but scenario 'st12_paper' runs detector 'paper'"));
  }
}

TEST(ComparisonTest, EveryProfileRunsTheSameTrialsAndTheRowsSaySo) {
  // Two methods on the test model: MAXDEPTH 2 against 3, with seeksim's detector.
  const std::string model = testing::GreenBoxTestModel();
  const std::string shallow = testing::TempFile("profile_shallow.yaml",
                                                "kind: green_box\nmodel: " + model + "\nsearch: {max_depth: 2}\n");
  const std::string deep = testing::TempFile("profile_deep.yaml", "kind: green_box\nmodel: " + model + "\nsearch: {max_depth: 3}\n");
  std::ostringstream log;
  const ComparisonReport r = RunComparison({"st12_green_box"}, {shallow, deep}, 4, log);
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_EQ(r.rows[0].profile, "profile_shallow");
  EXPECT_EQ(r.rows[1].profile, "profile_deep");
  ASSERT_EQ(r.rows[0].layouts.size(), 4u);
  EXPECT_EQ(r.rows[0].layouts, r.rows[1].layouts);
  int present = 0;
  for (const auto& l : r.rows[0].layouts) present += l.has_value();
  EXPECT_EQ(present, r.rows[0].score.present);
  EXPECT_EQ(r.rows[0].score.present, r.rows[1].score.present);
  const nlohmann::json j = ComparisonJson(r);
  ASSERT_EQ(j.at("rows").size(), 2u);
  for (const char* key : {"scenario", "profile", "success_rate", "false_found_rate", "false_absent_rate", "snapshots_present_median",
                          "snapshots_present_max", "snapshots_absent_max", "error3d_mm_median", "error3d_mm_p95"}) {
    EXPECT_TRUE(j["rows"][0].contains(key)) << key;
  }
  EXPECT_TRUE(j.at("paired").get<bool>());
  EXPECT_DOUBLE_EQ(j["rows"][1]["success_rate"].get<double>(), r.rows[1].score.success_rate);
  const std::string table = FormatComparison(r);
  EXPECT_THAT(table, HasSubstr("profile_shallow"));
  EXPECT_THAT(table, HasSubstr("profile_deep"));
}

}  // namespace
}  // namespace seeksim::scenarios
