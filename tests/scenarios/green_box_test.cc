// Closed loop: train the detector in simulation, then the ST12 searches for
// the box with the real renderer, detector and planner.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "scenarios/green_box_training.h"
#include "scenarios/green_box_trials.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::scenarios {
namespace {

class GreenBoxClosedLoopTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_dir_ = ::testing::TempDir() + "/green_box_test_model";
    GreenBoxTrainingOptions train;
    train.placements = 2;
    std::ostringstream log;
    TrainGreenBox(train, log).model.Save(model_dir_);
  }
  static std::string model_dir_;
};
std::string GreenBoxClosedLoopTest::model_dir_;

TEST_F(GreenBoxClosedLoopTest, PresentBoxIsFoundWithinOneCentimetre) {
  GreenBoxTrialOptions o;
  o.trials = 3;
  o.seed = 21;
  o.model_dir = model_dir_;
  std::ostringstream log;
  const GreenBoxSummary s = RunGreenBoxTrials(o, log);
  for (const GreenBoxTrial& t : s.runs) {
    ASSERT_TRUE(t.present);
    EXPECT_EQ(t.result.status, planner::SearchStatus::kFound) << log.str();
    EXPECT_LT(t.error_mm, 10.0) << log.str();
  }
}

TEST_F(GreenBoxClosedLoopTest, AbsentBoxIsNotFound) {
  GreenBoxTrialOptions o;
  o.trials = 2;
  o.absent_rate = 1.0;
  o.seed = 22;
  o.model_dir = model_dir_;
  std::ostringstream log;
  const GreenBoxSummary s = RunGreenBoxTrials(o, log);
  EXPECT_EQ(s.false_found, 0) << log.str();
  EXPECT_EQ(s.success_rate, 1.0) << log.str();
}

}  // namespace
}  // namespace seeksim::scenarios
