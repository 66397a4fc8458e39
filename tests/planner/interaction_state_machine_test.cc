#include "planner/interaction_state_machine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "sim/check.h"

namespace seeksim::planner {
namespace {

constexpr double kFrameS = 1.0 / 15;
const Eigen::Vector3d kFingertip(0, 0, 0.3);
const Eigen::Vector3d kMug(1.0, 0.0, 0.05);
const Eigen::Vector3d kInMicrowave(1.5, 1.0, 0.0);  // on the table plane, inside the microwave's area
const Eigen::Vector3d kNowhere(0.2, -1.5, 0.0);     // on the table plane, in no area

WorldModel Kitchen() {
  WorldModel w;
  w.objects = {{"mug", kMug, {0.08, 0.08, 0.10}, true, "test"},
               {"bowl", {1.0, 0.5, 0.04}, {0.17, 0.17, 0.08}, true, "test"},
               {"microwave", {1.5, 1.0, 0.2}, {0.34, 0.5, 0.28}, false, "test"},
               {"shelf", {1.5, 1.2, 0.3}, {0.4, 1.2, 1.2}, false, "test"}};
  w.areas = {AreaOfObject(w.objects[2], "heat", 0.05), AreaOfObject(w.objects[3], "put away", 0.0)};
  return w;
}

std::optional<PointingRay> At(const Eigen::Vector3d& p) { return PointingRay::Make(kFingertip, p - kFingertip); }

// Runs the machine at 15 Hz from t = 0 to end_s with the ray `script(t)`.
InteractionStateMachine RunScript(double end_s, const std::function<std::optional<PointingRay>(double)>& script,
                            InteractionOptions options = {}) {
  InteractionStateMachine fsm(Kitchen(), options);
  for (int k = 0; k * kFrameS <= end_s + 1e-9; ++k) fsm.Update(k * kFrameS, script(k * kFrameS));
  return fsm;
}

TEST(InteractionStateMachineTest, PointHoldAndDragIntoTheMicrowaveHeatsTheMug) {
  const InteractionStateMachine fsm = RunScript(7, [](double t) { return At(t < 4 ? kMug : kInMicrowave); });
  EXPECT_EQ(fsm.visited_states(), (std::vector<int>{1, 2, 3, 4, 5}));
  ASSERT_TRUE(fsm.command().has_value());
  EXPECT_EQ(*fsm.command(), "<heat the mug>");
  const std::vector<InteractionTransition>& tr = fsm.transitions();
  EXPECT_NEAR(tr[0].time_s, 1.0, kFrameS);  // selected after 1 s of pointing
  EXPECT_NEAR(tr[1].time_s, 3.0, kFrameS);  // confirmed after 2 s more
  EXPECT_EQ(tr[1].object, "mug");
  EXPECT_EQ(tr[3].area, "microwave");
  // In the area from ~4.1 s (the drag's median window), then 1 s of dwell.
  EXPECT_NEAR(*fsm.command_time_s(), 5.1, 0.1);
  // The virtual mug rests on the table inside the microwave's area.
  const WorldObject& mug = fsm.world().objects[0];
  EXPECT_NEAR(mug.centre_B.x(), 1.5, 1e-9);
  EXPECT_NEAR(mug.centre_B.z(), 0.05, 1e-9);
}

TEST(InteractionStateMachineTest, AnObjectInsideTwoAreasTakesTheSmallerOne) {
  const InteractionStateMachine fsm = RunScript(7, [](double t) { return At(t < 4 ? kMug : Eigen::Vector3d(1.5, 1.0, 0)); });
  EXPECT_EQ(fsm.transitions().back().area, "microwave");
  const InteractionStateMachine shelf = RunScript(7, [](double t) { return At(t < 4 ? kMug : Eigen::Vector3d(1.5, 1.7, 0)); });
  ASSERT_TRUE(shelf.command().has_value());
  EXPECT_EQ(*shelf.command(), "<put away the mug>");
}

TEST(InteractionStateMachineTest, PointingAtEmptySpaceSelectsNothing) {
  const InteractionStateMachine fsm = RunScript(5, [](double) { return At(kNowhere); });
  EXPECT_EQ(fsm.visited_states(), (std::vector<int>{1}));
  EXPECT_FALSE(fsm.selected().has_value());
  EXPECT_FALSE(fsm.command().has_value());
}

TEST(InteractionStateMachineTest, StaticObjectsCannotBeSelected) {
  const InteractionStateMachine fsm = RunScript(5, [](double) { return At({1.5, 1.0, 0.2}); });  // the microwave's centre
  EXPECT_EQ(fsm.visited_states(), (std::vector<int>{1}));
}

TEST(InteractionStateMachineTest, PointingAwayBeforeConfirmationReturnsToWaiting) {
  const InteractionStateMachine fsm = RunScript(6, [](double t) { return At(t < 2 ? kMug : kNowhere); });
  EXPECT_EQ(fsm.visited_states(), (std::vector<int>{1, 2, 1}));
  EXPECT_NEAR(fsm.transitions()[1].time_s, 2.0 + InteractionOptions{}.max_gap_s, 2 * kFrameS);
  EXPECT_FALSE(fsm.command().has_value());
}

TEST(InteractionStateMachineTest, SwitchingToAnotherObjectStartsItsOwnCount) {
  const InteractionStateMachine fsm = RunScript(4, [](double t) { return At(t < 1.5 ? kMug : Eigen::Vector3d(1.0, 0.5, 0.04)); });
  EXPECT_EQ(fsm.visited_states(), (std::vector<int>{1, 2, 1, 2}));
  EXPECT_EQ(fsm.transitions().back().object, "bowl");
  EXPECT_NEAR(fsm.transitions().back().time_s, 1.5 + InteractionOptions{}.max_gap_s + 1.0, 2 * kFrameS);
}

TEST(InteractionStateMachineTest, AnObjectDraggedOutsideEveryAreaEmitsNoCommand) {
  const InteractionStateMachine fsm = RunScript(10, [](double t) { return At(t < 4 ? kMug : kNowhere); });
  EXPECT_EQ(fsm.state(), InteractionState::kMoving);
  EXPECT_FALSE(fsm.command().has_value());
  EXPECT_FALSE(fsm.area().has_value());
}

TEST(InteractionStateMachineTest, MissedDetectionsShorterThanTheGapDoNotBreakASelection) {
  // Every third frame has no pointing hand.
  const InteractionStateMachine fsm = RunScript(7, [](double t) -> std::optional<PointingRay> {
    if (static_cast<int>(std::lround(t / kFrameS)) % 3 == 2) return std::nullopt;
    return At(t < 4 ? kMug : kInMicrowave);
  });
  EXPECT_EQ(fsm.visited_states(), (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_NEAR(*fsm.command_time_s(), 5.1, 0.15);
}

TEST(InteractionStateMachineTest, SeededHandJitterDoesNotBreakASelection) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> jitter(0.0, 0.004);  // 4 mm at the fingertip, ~0.4 deg of direction
  const InteractionStateMachine fsm = RunScript(7, [&](double t) {
    const Eigen::Vector3d tip = kFingertip + Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
    const Eigen::Vector3d target = (t < 4 ? kMug : kInMicrowave) + Eigen::Vector3d(jitter(rng), jitter(rng), 0) * 2;
    return std::optional<PointingRay>(PointingRay::Make(tip, target - tip));
  });
  EXPECT_EQ(fsm.visited_states(), (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(*fsm.command(), "<heat the mug>");
}

TEST(InteractionStateMachineTest, TimingsAreParameters) {
  InteractionOptions fast;
  fast.select_s = 0.5;
  fast.confirm_s = 0.5;
  fast.dwell_s = 0.5;
  const InteractionStateMachine fsm = RunScript(7, [](double t) { return At(t < 2 ? kMug : kInMicrowave); }, fast);
  EXPECT_NEAR(fsm.transitions()[0].time_s, 0.5, kFrameS);
  EXPECT_NEAR(fsm.transitions()[1].time_s, 1.0, kFrameS);
  EXPECT_NEAR(*fsm.command_time_s(), 2.6, 0.1);
}

TEST(InteractionStateMachineTest, BadTimesAndOptionsAreErrors) {
  InteractionStateMachine fsm(Kitchen());
  fsm.Update(1.0, std::nullopt);
  EXPECT_THROW(fsm.Update(0.5, std::nullopt), Error);
  EXPECT_THROW(fsm.Update(NAN, std::nullopt), Error);
  InteractionOptions bad;
  bad.max_ray_distance = 0;
  try {
    InteractionStateMachine(Kitchen(), bad);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("max_ray_distance"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(InteractionOptions{}.Validate());
}

}  // namespace
}  // namespace seeksim::planner
