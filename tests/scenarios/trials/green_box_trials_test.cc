// Closed loop: train the detector in simulation, then the ST12 searches for
// the box with the real renderer, detector and planner.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "scenarios/setup/green_box_setup.h"
#include "scenarios/training/model_cache.h"
#include "scenarios/trials/green_box_trials.h"
#include "planner/region.h"
#include "sim/check.h"
#include "tests/support/green_box_test_model.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::scenarios {
namespace {

// The closed-loop tests' detector (tests/support/green_box_test_model.h).
std::string TestModel() { return testing::GreenBoxTestModel(); }

TEST(GreenBoxTestModel, IsTrainedOnce) {
  const std::string dir = TestModel();
  EXPECT_TRUE(std::filesystem::is_regular_file(dir + "/model.json"));
  EXPECT_EQ(TestModel(), dir);  // the second call finds it
}

class GreenBoxClosedLoopTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { model_dir_ = TestModel(); }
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
  // A closed loop with a test-sized model (600 samples a class): two of three found, every found box
  // within 1 cm in 3D (the shipped figures, with 1000 and 3000, are in docs/measured.md).
  int found = 0;
  for (const GreenBoxTrial& t : s.runs) {
    ASSERT_TRUE(t.present);
    if (t.result.status != planner::SearchStatus::kFound) continue;
    ++found;
    EXPECT_LT(t.error_mm, 10.0) << log.str();
  }
  EXPECT_GE(found, 2) << log.str();
}

TEST_F(GreenBoxClosedLoopTest, AbsentBoxIsNotFound) {
  GreenBoxTrialOptions o;
  o.trials = 2;
  o.absent_rate = 1.0;
  o.seed = 22;
  o.model_dir = model_dir_;
  std::ostringstream log;
  const GreenBoxSummary s = RunGreenBoxTrials(o, log);
  EXPECT_EQ(s.score.false_positives, 0) << log.str();
  EXPECT_EQ(s.score.success_rate, 1.0) << log.str();
}

TEST_F(GreenBoxClosedLoopTest, UpCloseTheLookalikesScoreFarBelowTheBox) {
  // Rendered views 0.35 m above each object, as the approach after a FOUND takes them: the box's
  // print verifies (shape and texture high); the tin and the bottle pack, which pass the colour
  // test, do not. (Whether a search with them in the workspace ends "absent" is measured, not
  // asserted: green_box_lookalikes in docs/measured.md.)
  GreenBoxScene scene = GreenBoxScene::Load();
  const detector::fusion::FusionDetector detector(detector::fusion::FusionModel::Load(model_dir_));
  const Eigen::VectorXd home = scene.arm->joint_positions();
  auto best_candidate = [&](const Eigen::Vector2d& at) {
    sim::IkOptions ik;
    ik.free_roll = true;
    ik.initial_guesses = {home};
    const sim::IkResult solution = scene.arm->SolveIk(planner::LookDownPose(at, 0.35, 0.0), ik);
    EXPECT_TRUE(solution.solved()) << solution.message;
    scene.arm->MoveTo(solution.q);
    sim::RenderOptions render;
    render.labels = false;
    sim::RgbdFrame frame = scene.renderer->Render(*scene.world, scene.world->camera_id(scene.arm->camera()), render);
    frame.depth = cv::Mat();  // the colour camera
    auto prepared = detector.Prepare(frame, scene.arm->camera_pose());
    detector.ReadAll(prepared);
    detector::fusion::SensorScores best;
    for (const auto& c : prepared.candidates) {
      if (c.shape + c.texture > best.shape + best.texture) best = {0, c.shape, c.texture};
    }
    return best;
  };
  scene.PlaceBox(0.32, -0.12, 0.4);
  const detector::fusion::SensorScores box = best_candidate({0.32, -0.12});
  EXPECT_GT(box.texture, 0.6);
  EXPECT_GT(box.shape, 0.5);
  scene.RemoveBox();
  for (const std::string kind : {"tin", "bottle_pack"}) {
    scene.RemoveLookalikes();
    scene.PlaceLookalike(kind, 0.32, -0.12, 0.4);
    const detector::fusion::SensorScores other = best_candidate({0.32, -0.12});
    EXPECT_LT(other.texture, 0.35) << kind;
    EXPECT_LT(other.shape, 0.3) << kind;
  }
}

TEST_F(GreenBoxClosedLoopTest, TheSensorOrderSkipsSensorsAndChangesNoTrialsOutcome) {
  const detector::fusion::FusionModel model = detector::fusion::FusionModel::Load(model_dir_);
  EXPECT_EQ(model.sensor_order.policy, "greedy");
  EXPECT_EQ(model.sensor_order.sensors[0], detector::fusion::Sensor::kColour);
  // Look-alikes in every trial, the box in half: looks a sensor can settle early.
  GreenBoxTrialOptions o;
  o.trials = 4;
  o.seed = 23;
  o.absent_rate = 0.5;
  o.lookalikes_min = 2;
  o.lookalikes_max = 3;
  o.model_dir = model_dir_;
  std::ostringstream log;
  const GreenBoxSummary ordered = RunGreenBoxTrials(o, log);
  o.view.ordered_sensors = false;
  const GreenBoxSummary all = RunGreenBoxTrials(o, log);
  int settled = 0;
  for (size_t i = 0; i < ordered.runs.size(); ++i) {
    const GreenBoxTrial &a = ordered.runs[i], &b = all.runs[i];
    settled += a.settled_early;
    EXPECT_EQ(b.settled_early, 0);
    EXPECT_EQ(a.result.status, b.result.status) << "trial " << i << "\n" << log.str();
    EXPECT_EQ(a.result.snapshots, b.result.snapshots) << "trial " << i;
    EXPECT_EQ(a.success, b.success) << "trial " << i;
    // The approach reads its views' sensors at its end: the refined pose is the baseline's.
    ASSERT_EQ(a.result.location.has_value(), b.result.location.has_value()) << "trial " << i;
    if (a.result.location) {
      EXPECT_EQ(a.result.location->centre_B, b.result.location->centre_B) << "trial " << i;
    }
    ASSERT_EQ(a.result.steps.size(), b.result.steps.size()) << "trial " << i;
    for (size_t k = 0; k < a.result.steps.size(); ++k) {
      EXPECT_EQ(a.result.steps[k].outcome, b.result.steps[k].outcome) << "trial " << i << " step " << k;
      // A look settled early left a sensor unread; one read whole has the baseline's scores.
      const auto &sa = a.result.steps[k].scores, &sb = b.result.steps[k].scores;
      if (sa && sb && sa->shape_read && sa->texture_read == sb->texture_read) {
        EXPECT_EQ(sa->shape, sb->shape);
      }
    }
  }
  EXPECT_GT(settled, 0) << "no look was settled before its last sensor";
}

TEST_F(GreenBoxClosedLoopTest, AFailingDetectorIsRecordedNotFatal) {
  GreenBoxTrialOptions o;
  o.trials = 2;
  o.seed = 23;
  o.model_dir = model_dir_;
  o.view.width = 320;
  o.view.height = 240;
  o.view.faults.Set("detector_exception", 1.0);
  std::ostringstream log;
  const GreenBoxSummary s = RunGreenBoxTrials(o, log);
  EXPECT_EQ(s.score.trial_errors, 0) << log.str();
  EXPECT_EQ(s.score.success_rate, 0.0) << log.str();
  EXPECT_GT(s.score.lost_views, 0);
  for (const GreenBoxTrial& t : s.runs) {
    EXPECT_FALSE(t.result.declared_present());
    ASSERT_FALSE(t.result.steps.empty());
    EXPECT_NE(t.result.steps.front().message.find("detector failed: injected detector exception"), std::string::npos)
        << t.result.steps.front().message;
    // Each region was looked at twice (one retry), and both looks count as snapshots.
    EXPECT_EQ(t.result.snapshots, 2 * static_cast<int>(t.result.steps.size()));
  }
}

TEST_F(GreenBoxClosedLoopTest, LostFramesAreRetriedAndTheBoxIsStillFound) {
  GreenBoxTrialOptions o;
  o.trials = 3;
  o.seed = 23;  // seed 21's 16 looks happen to draw no drop at 0.3
  o.model_dir = model_dir_;
  o.view.faults.Set("dropped_frame", 0.3);
  std::ostringstream log;
  const GreenBoxSummary s = RunGreenBoxTrials(o, log);
  EXPECT_GT(s.score.lost_views, 0) << log.str();
  EXPECT_GE(s.score.success_rate, 2.0 / 3) << log.str();
}

TEST_F(GreenBoxClosedLoopTest, FixedPositionsCycleUnderEachLuminosityAndTheLookalikesArePlaced) {
  GreenBoxTrialOptions o;
  o.seed = 24;
  o.model_dir = model_dir_;
  o.view.width = 320;
  o.view.height = 240;
  o.positions = {Eigen::Vector3d(0.35, 0.30, 0), Eigen::Vector3d(-0.30, -0.38, 1.0)};
  o.luminosities = {0.6, 1.4};
  o.trials = 4;
  o.lookalikes_min = o.lookalikes_max = 2;
  std::ostringstream log;
  const GreenBoxSummary s = RunGreenBoxTrials(o, log);
  ASSERT_EQ(s.runs.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(s.runs[i].truth, o.positions[i % 2]);
    EXPECT_EQ(s.runs[i].luminosity, o.luminosities[i / 2]);
    EXPECT_TRUE(s.runs[i].error.empty()) << s.runs[i].error;
    ASSERT_EQ(s.runs[i].layout.lookalikes.size(), 2u);
    EXPECT_NE(s.runs[i].layout.lookalikes[0].kind, s.runs[i].layout.lookalikes[1].kind);
  }
  GreenBoxScene scene = GreenBoxScene::Load();
  std::mt19937_64 rng(1);
  for (const std::string& kind : LookalikeKinds()) {
    const int body = scene.lookalike_bodies.at(kind);
    const Eigen::Vector3d d = scene.RandomPlacement(rng, 0.57, body);
    scene.PlaceLookalike(kind, d.x(), d.y(), d.z());
    EXPECT_LT((scene.world->body_pose(body).translation().head<2>() - d.head<2>()).norm(), 1e-9) << kind;
  }
  EXPECT_THROW(scene.PlaceLookalike("vase", 0.3, 0.3, 0), Error);
  scene.SetClutter(false);
  for (int b : scene.clutter_bodies) EXPECT_GT(scene.world->body_pose(b).translation().head<2>().norm(), 5.0);
}

}  // namespace
}  // namespace seeksim::scenarios
