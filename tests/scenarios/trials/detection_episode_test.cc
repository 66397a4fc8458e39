// A detection trial a view at a time (scenarios/trials/detection_episode.h), with the real renderer,
// sensor model and graph detector: its rules for ending, views that take no view, the frame without
// labels, and seed 000's own policy through it giving DetectionExperiment's trials.

#include "scenarios/trials/detection_episode.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "scenarios/trials/detection_experiment.h"
#include "sim/check.h"
#include "tests/support/error_of.h"

namespace seeksim::scenarios {
namespace {

using ::testing::HasSubstr;
using testing::ErrorOf;

DetectionScenario Small(double absent_rate) {
  DetectionScenario s;
  s.name = "small_drawers";
  s.trials = 4;
  s.width = 320;
  s.height = 240;
  s.views = 3;
  s.absent_rate = absent_rate;
  return s;
}

TEST(DetectionEpisodeTest, AStopBeforeAnyViewDeclaresNothing) {
  DetectionExperiment present(Small(0.0)), absent(Small(1.0));
  for (DetectionExperiment* e : {&present, &absent}) {
    auto episode = e->BeginTrial(0);
    EXPECT_FALSE(episode->done());
    EXPECT_EQ(episode->last_frame(), nullptr);
    EXPECT_EQ(episode->Act(DetectionAction::Stop()), ViewResult::kNone);
    EXPECT_TRUE(episode->done());
    EXPECT_THROW(episode->Act(DetectionAction::Home()), Error);
    const DetectionTrial t = std::any_cast<DetectionTrial>(episode->Finish().record);
    EXPECT_EQ(t.views, 0);
    EXPECT_TRUE(t.error.empty()) << t.error;
    EXPECT_EQ(t.success, !t.present);
    EXPECT_EQ(t.present, e == &present);
    ASSERT_FALSE(t.messages.empty());
    EXPECT_EQ(t.messages.back(), "stopped before any view");
  }
}

TEST(DetectionEpisodeTest, AnUnreachableViewTakesNoViewAndAHomeViewFindsTheDrawer) {
  DetectionExperiment e(Small(0.0));
  auto episode = e.BeginTrial(1);
  // Far behind the Baxter and above it: out of the arm's reach.
  EXPECT_EQ(episode->Act(DetectionAction::From({-4, 0, 3}, episode->home_look())), ViewResult::kUnreachable);
  EXPECT_EQ(episode->views(), 0);
  EXPECT_EQ(episode->last_frame(), nullptr);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(ErrorOf([&] { episode->Act(DetectionAction::From({nan, 0, 1}, episode->home_look())); }),
              HasSubstr("must be finite"));
  ViewResult r = ViewResult::kUnreachable;
  while (r == ViewResult::kUnreachable && !episode->done()) r = episode->Act(DetectionAction::Home());
  ASSERT_EQ(r, ViewResult::kScored);
  EXPECT_EQ(episode->views(), 1);
  ASSERT_NE(episode->last_frame(), nullptr);
  EXPECT_EQ(episode->last_frame()->width(), 320);
  EXPECT_EQ(episode->last_frame()->height(), 240);
  // The drawer in view (as every shipped first view shows it): found, and the trial has ended.
  EXPECT_GT(episode->detections().count(), 0u);
  EXPECT_TRUE(episode->done());
  EXPECT_FALSE(episode->next_view());
  const DetectionTrial t = std::any_cast<DetectionTrial>(episode->Finish().record);
  EXPECT_TRUE(t.success);
  EXPECT_EQ(t.views_to_detect, 1);
  EXPECT_THROW(episode->Finish(), Error);
}

TEST(DetectionEpisodeTest, WithoutTheTargetTheGraphPlansViewsUntilTheyAreSpent) {
  DetectionExperiment e(Small(1.0));
  auto episode = e.BeginTrial(0);
  DriveSecondLook(*episode, true);
  EXPECT_TRUE(episode->done());
  EXPECT_LE(episode->views(), 3);
  const DetectionTrial t = std::any_cast<DetectionTrial>(episode->Finish().record);
  EXPECT_FALSE(t.present);
  EXPECT_TRUE(t.success);
  EXPECT_EQ(t.detections, 0);
  // The empty room's surfaces (the floor, a wall) pass some of the drawer's constraints: looked at again.
  EXPECT_GT(t.views, 1);
  ASSERT_FALSE(t.messages.empty());
  EXPECT_THAT(t.messages.front(), HasSubstr("second look at surface"));
  // The policy through the episode is the experiment's own trial, draw for draw.
  DetectionExperiment again(Small(1.0));
  const DetectionTrial run = again.RunDetectionTrial(0);
  EXPECT_EQ(run.views, t.views);
  EXPECT_EQ(run.messages, t.messages);
}

TEST(DetectionEpisodeTest, ATrialOutsideTheScenarioIsRefused) {
  DetectionExperiment e(Small(0.0));
  EXPECT_THAT(ErrorOf([&] { e.BeginTrial(4); }), HasSubstr("trial 4 is not one of its 4 trials"));
}

}  // namespace
}  // namespace seeksim::scenarios
