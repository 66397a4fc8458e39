// Every Experiment of trials/ against the interface's promises: trial i drawn
// from DerivedSeed(seed, i) alone (run alone, it equals the same trial of a
// whole run, whatever ran before it), the scorecard of Run is the scorecard of
// its outcomes, and the kind's copies at a grid point change only that point.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <sstream>

#include "scenarios/experiments/derived_seed.h"
#include "scenarios/training/model_cache.h"
#include "scenarios/trials/detection_experiment.h"
#include "scenarios/trials/green_box_experiment.h"
#include "sim/check.h"
#include "sim/simulation_error.h"
#include "tests/support/error_of.h"

namespace seeksim::scenarios {
namespace {

// What must be equal between two runs of a trial (not its wall time).
void ExpectSameOutcome(const TrialOutcome& a, const TrialOutcome& b) {
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.present, b.present);
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.snapshots, b.snapshots);
  EXPECT_EQ(a.false_positives, b.false_positives);
  EXPECT_EQ(a.missed, b.missed);
  EXPECT_EQ(a.error_mm.has_value(), b.error_mm.has_value());
  if (a.error_mm && b.error_mm) {
    EXPECT_DOUBLE_EQ(*a.error_mm, *b.error_mm);
  }
  EXPECT_EQ(a.description, b.description);
}

void ExpectTrialsStandAlone(const std::function<std::unique_ptr<Experiment>()>& make) {
  std::unique_ptr<Experiment> whole = make();
  std::vector<TrialOutcome> in_order;
  for (int i = 0; i < whole->trials(); ++i) in_order.push_back(whole->RunTrial(i));
  // A fresh experiment runs the last trial first, then the first: each as in the whole run.
  std::unique_ptr<Experiment> alone = make();
  const int last = alone->trials() - 1;
  ExpectSameOutcome(alone->RunTrial(last), in_order[last]);
  ExpectSameOutcome(alone->RunTrial(0), in_order[0]);
  EXPECT_EQ(in_order[last].seed, DerivedSeed(alone->seed(), last));
  EXPECT_THROW(alone->RunTrial(alone->trials()), Error);
  EXPECT_THROW(alone->RunTrial(-1), Error);
  std::ostringstream log;
  const Scorecard s = alone->Run(log).score;
  EXPECT_EQ(s.trials, alone->trials());
  EXPECT_EQ(s.kind, alone->kind());
  EXPECT_DOUBLE_EQ(s.success_rate, ScoreTrials(s.scenario, s.kind, s.seed, in_order).success_rate);
}

TEST(DetectionExperimentTest, EachTrialStandsAlone) {
  DetectionScenario d = LoadDetectionScenario("drawer_detection");
  d.trials = 3;
  d.absent_rate = 0.4;
  d.width = 320;
  d.height = 240;
  ExpectTrialsStandAlone([&] { return std::make_unique<DetectionExperiment>(d); });
}

TEST(DetectionExperimentTest, AGridPointChangesTheTemplateAndABadNameIsAnError) {
  DetectionScenario d = LoadDetectionScenario("drawer_detection");
  d.trials = 2;
  d.width = 320;
  d.height = 240;
  const DetectionExperiment drawer(d);
  EXPECT_THROW(drawer.CheckParameter("back.size.width[0]"), Error);
  EXPECT_NO_THROW(drawer.CheckParameter("front.size.width[0]"));
  // A front at most 0.1 m high is no drawer's (the cabinets' are 0.14-0.18 m, and fronts the
  // segmentation merges are higher still): the drawer is never found with it. A lower bound of
  // 0.5 m was not enough, since three merged fronts of a large cabinet measure 0.5-0.56 m.
  std::unique_ptr<Experiment> narrow = drawer.At({{"front.size.width[1]", 0.1}});
  std::ostringstream log;
  EXPECT_EQ(narrow->Run(log).score.success_rate, 0.0) << log.str();
  EXPECT_EQ(narrow->trials(), 2);
  // The same trials with the shipped template find the drawer: the grid point is what failed them.
  std::ostringstream shipped_log;
  EXPECT_GT(drawer.At({})->Run(shipped_log).score.success_rate, 0.0) << shipped_log.str();
}

// Only the simulation's failure is a trial's error; any other exception is a bug that stops the run,
// naming the trial and its seed.
TEST(DetectionExperimentTest, OnlyASimulationErrorEndsATrialAsAnError) {
  DetectionScenario d = LoadDetectionScenario("drawer_detection");
  d.trials = 2;
  d.width = 160;
  d.height = 120;
  DetectionExperiment unstable(d);
  unstable.set_after_place([](TargetScene&) { throw sim::SimulationError("qpos[3] = nan"); });
  std::ostringstream log;
  const Scorecard s = unstable.Run(log).score;
  EXPECT_EQ(s.trial_errors, 2);
  EXPECT_EQ(unstable.RunDetectionTrial(1).error, "qpos[3] = nan");
  DetectionExperiment buggy(d);
  buggy.set_after_place([](TargetScene&) { throw std::logic_error("index out of range"); });
  EXPECT_THAT(testing::ErrorOf([&] { buggy.RunTrial(1); }),
              ::testing::HasSubstr("drawer_detection: trial 1 (seed " + std::to_string(DerivedSeed(d.seed, 1)) +
                                   "): index out of range"));
}

class GreenBoxExperimentTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    GreenBoxTrainingOptions train;  // a small model: these tests check the interface, not the search's quality
    train.samples_per_class = 60;
    train.width = 320;
    train.height = 240;
    std::ostringstream log;
    model_dir_ = CachedGreenBoxModel(train, ::testing::TempDir() + "/seeksim_model_cache", log);
  }
  static std::string model_dir_;
};
std::string GreenBoxExperimentTest::model_dir_;

TEST_F(GreenBoxExperimentTest, EachTrialStandsAloneAndAGridPointSetsACopy) {
  GreenBoxTrialOptions o;
  o.trials = 3;
  o.seed = 5;
  o.absent_rate = 0.4;
  o.model_dir = model_dir_;
  o.view.width = 320;
  o.view.height = 240;
  ExpectTrialsStandAlone([&] { return std::make_unique<GreenBoxExperiment>(o); });
  // A grid point sets the search on a copy; invalid points are errors.
  const GreenBoxExperiment box(o);
  std::unique_ptr<Experiment> deep = box.At({{"MAXDEPTH", 4}, {"MaxProbValue", 0.95}});
  const auto& options = dynamic_cast<const GreenBoxExperiment&>(*deep).options();
  EXPECT_EQ(options.search.max_depth, 4);
  EXPECT_DOUBLE_EQ(options.search.max_prob, 0.95);
  EXPECT_EQ(box.options().search.max_depth, o.search.max_depth);  // the base is unchanged
  EXPECT_THROW(box.At({{"MinProbValue", 0.99}}), Error);            // MinProb >= MaxProb
  EXPECT_THROW(box.At({{"MAXDEPTH", 2.5}}), Error);                 // not an integer
  EXPECT_THROW(box.CheckParameter("depth"), Error);
  EXPECT_THROW(box.CheckParameter("colour_found"), Error);          // cut-offs need --dataset
}

}  // namespace
}  // namespace seeksim::scenarios
