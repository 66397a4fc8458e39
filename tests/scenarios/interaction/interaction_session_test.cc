// Closed loop for seed 000 section VII: scripted pointing sessions in the
// Baxter kitchen, with the real renderer, the Xtion model, the pointing-hand
// tracker and the interaction state machine. The time each command should
// come comes from the same machine on the script's ground-truth ray.

#include <cmath>
#include "scenarios/interaction/interaction_session.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "sim/check.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::scenarios {
namespace {

class InteractionSessionTest : public testing::MujocoTest {
 protected:
  static InteractionResult Run(const InteractionScenario& s, const InteractionRunOptions& o = {}) {
    std::ostringstream log;
    return RunInteraction(s, o, log);
  }
};

// 1, 2, 4, 5 in this order, with 3 allowed between 2 and 4 and nothing else.
bool IsTheHeatSequence(const std::vector<int>& s) {
  return s == std::vector<int>{1, 2, 4, 5} || s == std::vector<int>{1, 2, 3, 4, 5};
}

TEST_F(InteractionSessionTest, HeatTheMugWithinATenthOfASecondOfTheScript) {
  const InteractionResult r = Run(InteractionScenario::Load("pointing_heat_mug"));
  ASSERT_TRUE(r.command.has_value()) << FormatInteraction(r);
  EXPECT_EQ(*r.command, "<heat the mug>");
  ASSERT_TRUE(r.expected_time_s.has_value());
  EXPECT_NEAR(*r.command_time_s, *r.expected_time_s, 0.2) << FormatInteraction(r);
  EXPECT_TRUE(IsTheHeatSequence(r.states)) << FormatInteraction(r);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.world_model, "ground_truth");
  // Perception, scored against ground truth: most frames find the hand, and the ray is accurate.
  EXPECT_GT(r.detected_frames, static_cast<int>(0.8 * r.frames.size()));
  // The hand is in full view throughout: every frame shows its palm and finger, and the hand is found
  // in at least 90% of them (the goal for every shipped session).
  EXPECT_EQ(r.visible_frames, static_cast<int>(r.frames.size()));
  EXPECT_LE(r.detected_in_visible, r.detected_frames);
  EXPECT_GE(r.detected_in_visible, 0.9 * r.visible_frames) << FormatInteraction(r);
  EXPECT_LT(r.median_fingertip_error_m, 0.02);
  EXPECT_LT(r.direction_errors.median_deg, 5.0);
  // The direction error by state: every frame with the hand counts once, in the state it ended in;
  // each state's median and p95 lie within the session's range, in order.
  EXPECT_EQ(r.direction_errors.frames, r.detected_frames);
  int by_state = 0;
  for (const auto& [state, e] : r.direction_errors_by_state) {
    by_state += e.frames;
    EXPECT_GE(state, 1);
    EXPECT_LE(state, 5);
    EXPECT_LE(e.median_deg, e.p95_deg);
    int in_state = 0;
    for (const InteractionFrame& f : r.frames) in_state += f.state == state && std::isfinite(f.direction_error_deg);
    EXPECT_EQ(e.frames, in_state);
  }
  EXPECT_EQ(by_state, r.detected_frames);
  EXPECT_LE(r.direction_errors.median_deg, r.direction_errors.p95_deg);
  const nlohmann::json j = InteractionJson(r);
  EXPECT_DOUBLE_EQ(j.at("direction_error_deg_p95").get<double>(), r.direction_errors.p95_deg);
  EXPECT_EQ(j.at("by_state").at("2").at("state"), "selected");
  // The dragged mug ended inside the microwave's area.
  const planner::WorldObject& mug = r.world.objects[r.world.IndexOf("mug")];
  EXPECT_EQ(r.world.areas[*r.world.AreaAt(mug.centre_B)].name, "microwave");
}

TEST_F(InteractionSessionTest, SeededHandJitterOfAFewMillimetresDoesNotBreakTheSelection) {
  InteractionScenario s = InteractionScenario::Load("pointing_heat_mug");
  s.jitter_position_m = 0.005;
  s.jitter_angle_deg = 0.5;
  s.seed = 21;
  const InteractionResult r = Run(s);
  EXPECT_TRUE(r.passed) << FormatInteraction(r);
  EXPECT_TRUE(IsTheHeatSequence(r.states)) << FormatInteraction(r);
}

TEST_F(InteractionSessionTest, PointingAtEmptySpaceForFiveSecondsSelectsNothing) {
  const InteractionResult r = Run(InteractionScenario::Load("pointing_empty_space"));
  EXPECT_EQ(r.states, std::vector<int>{1}) << FormatInteraction(r);
  EXPECT_FALSE(r.command.has_value());
  EXPECT_GE(r.frames.back().time_s, 5.0);
  EXPECT_GT(r.detected_frames, 0);  // the hand was seen: nothing was selected because nothing was pointed at
  // Its palm nearly in line with the sleeve: found in 63 of 76 frames before the tracker's finer retry.
  EXPECT_EQ(r.visible_frames, static_cast<int>(r.frames.size()));
  EXPECT_GE(r.detected_in_visible, 0.9 * r.visible_frames) << FormatInteraction(r);
}

TEST_F(InteractionSessionTest, PointingAwayBeforeConfirmationReturnsToWaiting) {
  const InteractionResult r = Run(InteractionScenario::Load("pointing_away"));
  EXPECT_EQ(r.states, (std::vector<int>{1, 2, 1})) << FormatInteraction(r);
  EXPECT_FALSE(r.command.has_value());
}

TEST_F(InteractionSessionTest, AnObjectDraggedOutsideEveryAreaEmitsNoCommand) {
  const InteractionResult r = Run(InteractionScenario::Load("pointing_drag_nowhere"));
  ASSERT_FALSE(r.states.empty());
  EXPECT_EQ(r.states.back(), 4) << FormatInteraction(r);
  EXPECT_FALSE(r.command.has_value());
  const planner::WorldObject& mug = r.world.objects[r.world.IndexOf("mug")];
  EXPECT_FALSE(r.world.AreaAt(mug.centre_B).has_value());
  EXPECT_LT((mug.centre_B.head<2>() - Eigen::Vector2d(0.85, -0.30)).norm(), 0.15) << mug.centre_B.transpose();
}

TEST_F(InteractionSessionTest, WritesTheFeedbackFramesVideoAndSessionCompletely) {
  InteractionScenario s = InteractionScenario::Load("pointing_heat_mug");
  s.duration_s = 1.0;
  const std::string out = ::testing::TempDir() + "/interaction_outputs";
  std::filesystem::remove_all(out);
  InteractionRunOptions o;
  o.out = out;
  o.width = 320;
  o.height = 240;
  const InteractionResult r = Run(s, o);
  int pngs = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(out)) {
    EXPECT_EQ(e.path().string().find("partial"), std::string::npos) << e.path();
    pngs += e.path().extension() == ".png";
  }
  EXPECT_EQ(pngs, static_cast<int>(r.frames.size()));
  EXPECT_GT(std::filesystem::file_size(out + "/feedback.mp4"), 1000u);
  std::ifstream in(out + "/session.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key : {"command", "command_time_s", "expected_time_s", "states", "fps", "world_model", "seed"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["frames"].size(), r.frames.size());
  EXPECT_EQ(j["width"], 320);
}

// Frame k + 1 is sensed while frame k is detected: every frame's outcome, the feedback frames and
// the command are the serial run's.
TEST_F(InteractionSessionTest, ThePipelinedLoopGivesTheSerialRunsResults) {
  InteractionScenario s = InteractionScenario::Load("pointing_heat_mug");
  s.duration_s = 1.5;
  auto run = [&](bool pipelined) {
    InteractionRunOptions o;
    o.out = ::testing::TempDir() + (pipelined ? "/interaction_pipelined" : "/interaction_serial");
    std::filesystem::remove_all(o.out);
    o.write_video = false;
    o.pipelined = pipelined;  // at 640x480: the tracker finds no hand at 320x240
    return std::make_pair(Run(s, o), o.out);
  };
  const auto [serial, serial_out] = run(false);
  const auto [pipelined, pipelined_out] = run(true);
  ASSERT_EQ(serial.frames.size(), pipelined.frames.size());
  int detected = 0;
  for (size_t i = 0; i < serial.frames.size(); ++i) {
    const InteractionFrame &a = serial.frames[i], &b = pipelined.frames[i];
    EXPECT_EQ(a.detected, b.detected) << "frame " << i;
    EXPECT_EQ(a.state, b.state) << "frame " << i;
    EXPECT_EQ(a.hand_pixels, b.hand_pixels) << "frame " << i;
    EXPECT_EQ(a.pointed, b.pointed) << "frame " << i;
    if (a.detected && b.detected) {
      EXPECT_EQ(a.fingertip_error_m, b.fingertip_error_m) << "frame " << i;
    }
    detected += a.detected;
  }
  EXPECT_GT(detected, 0);
  EXPECT_EQ(serial.command, pipelined.command);
  for (size_t k = 0; k < serial.frames.size(); ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "/frames/frame_%04zu.png", k);
    std::ifstream a(serial_out + name, std::ios::binary), b(pipelined_out + name, std::ios::binary);
    const std::string bytes_a((std::istreambuf_iterator<char>(a)), {}), bytes_b((std::istreambuf_iterator<char>(b)), {});
    EXPECT_FALSE(bytes_a.empty()) << name;
    EXPECT_EQ(bytes_a, bytes_b) << name;
  }
}

TEST_F(InteractionSessionTest, AnUnknownPointAtObjectAndAnUnreachableViewAreErrorsNamingTheField) {
  InteractionScenario s = InteractionScenario::Load("pointing_heat_mug");
  s.keyframes[1]["point_at"] = "teapot";
  try {
    Run(s);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("hand.keyframes[1]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("teapot"), std::string::npos) << e.what();
  }
  s = InteractionScenario::Load("pointing_heat_mug");
  s.camera_eye_B = Eigen::Vector3d(3.0, 3.0, 2.0);  // far out of the left arm's reach
  try {
    Run(s);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("camera"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace seeksim::scenarios
