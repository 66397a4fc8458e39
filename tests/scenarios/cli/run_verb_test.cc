// `seeksim run`'s exit status: 2 when any trial ended by an error (the simulation or the trial's
// world failed), 0 otherwise; an injected fault loses views, never the trial.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/cli_run.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::scenarios {
namespace {

using ::testing::HasSubstr;
using testing::CliRun;
using testing::Seeksim;
using testing::TempFile;

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// A sensor whose minimum range no view near the cabinet clears: the trial has no view at all.
TEST(RunVerbTest, ExitsTwoWhenATrialEndedByAnError) {
  const std::string far = TempFile("run_verb_far_sensor.yaml", "min_range: 3.4\nmax_range: 3.5\n");
  const std::string scenario = TempFile("run_verb_unreachable.yaml",
                                        "kind: detection\ntarget: handle_drawer\ntrials: 1\nwidth: 160\nheight: 120\n"
                                        "sensor_noise: " + far + "\n");
  const std::string json = ::testing::TempDir() + "/run_verb_unreachable.json";
  const CliRun r = Seeksim("run " + scenario + " --json " + json);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("no view of the target was reachable"));
  EXPECT_THAT(r.output, HasSubstr("seeksim: run: 1 of 1 trials ended by an error"));
  EXPECT_EQ(ReadJson(json)["trial_errors"], 1);  // the figures are written all the same
}

TEST(RunVerbTest, AnInjectedDetectorFaultLosesViewsNotTheTrial) {
  const std::string scenario = TempFile("run_verb_faulty_detector.yaml",
                                        "kind: detection\ntarget: handle_drawer\ntrials: 2\nwidth: 160\nheight: 120\n"
                                        "views: 3\nfaults: {detector_exception: 1}\n");
  const std::string json = ::testing::TempDir() + "/run_verb_faulty_detector.json";
  const CliRun r = Seeksim("run " + scenario + " --json " + json);
  EXPECT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = ReadJson(json);
  EXPECT_EQ(j["trial_errors"], 0);
  EXPECT_EQ(j["lost_views"], 6);
  EXPECT_EQ(j["missed"], 2);  // nothing was declared where the drawer was
  EXPECT_EQ(j["success_rate"], 0.0);
}

TEST(RunVerbTest, ACleanRunExitsZero) {
  const CliRun r = Seeksim("run drawer_detection --trials 1 --width 160 --height 120");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("trials ended by an error            0.000"));
}

TEST(RunVerbTest, EverySearchSettingHasAFlagCheckedByTheSchema) {
  CliRun r = Seeksim("run st12_green_box --trials 1 --max-depth 7");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("--max-depth = 7 is outside [1, 6]"));
  r = Seeksim("run st12_green_box --trials 1 --best-found-min-prob 1.5");
  EXPECT_THAT(r.output, HasSubstr("--best-found-min-prob = 1.5 is outside [0, 1]"));
  r = Seeksim("run st12_green_box --trials 1 --max-prob 0.05");
  EXPECT_THAT(r.output, HasSubstr("MinProbValue = 0.1 must be below MaxProbValue = 0.05"));
  r = Seeksim("run drawer_detection --trials 1 --view-retries 2");
  EXPECT_THAT(r.output, HasSubstr("--view-retries does not apply to drawer_detection"));
}

}  // namespace
}  // namespace seeksim::scenarios
