// seeksim tune: the grid, the Pareto front and the recommendation on a scripted
// objective with a known optimum; the real sweep gives the same CSV with one
// worker and with two.

#include "scenarios/trials/tuning.h"

#include "scenarios/experiments/detection_scenario.h"
#include "scenarios/trials/detection_experiment.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "sim/check.h"
#include "tests/support/cli_run.h"

namespace seeksim::scenarios {
namespace {

TEST(TuningTest, GridIsTheCartesianProductLastParameterFastest) {
  const auto grid = GridPoints({ParseSweptParameter("MAXDEPTH=2:4", "--param"), ParseSweptParameter("MaxProbValue=0.8,0.9", "--param")});
  ASSERT_EQ(grid.size(), 6u);
  EXPECT_EQ(grid[0], (std::vector<double>{2, 0.8}));
  EXPECT_EQ(grid[1], (std::vector<double>{2, 0.9}));
  EXPECT_EQ(grid[5], (std::vector<double>{4, 0.9}));
  EXPECT_EQ(ParseSweptParameter("m=0:0.3:0.1", "--param").values.size(), 4u);
  EXPECT_THROW(ParseSweptParameter("m=3:1", "--param"), Error);
  EXPECT_THROW(ParseSweptParameter("m", "--param"), Error);
  EXPECT_THROW(ParseSweptParameter("m=1,,2", "--param"), Error);
}

TEST(TuningTest, APointThatFoundNothingIsNotOnTheFront) {
  std::vector<TunePoint> points(2);
  points[0].values = {1};
  points[0].score.success_rate = 0.8, points[0].score.snapshots_mean = 1, points[0].score.error_mm_median = 7.6;
  points[1].values = {2};
  points[1].score.success_rate = 0, points[1].score.snapshots_mean = 1, points[1].score.error_mm_median = 0;  // nothing found
  EXPECT_EQ(ParetoAndRecommend(points), 0);
  EXPECT_TRUE(points[0].pareto);
  EXPECT_FALSE(points[1].pareto);
}

TEST(TuningTest, SweepsAConstraintThresholdOfTheDrawerTemplate) {
  std::ostringstream log;
  DetectionScenario scenario = LoadDetectionScenario("drawer_detection");
  scenario.trials = 2;
  scenario.second_look = false;  // one view per trial: a second look may see the whole cabinet front as one surface
  DetectionExperiment drawer(scenario);
  TuneOptions o;
  o.params = {ParseSweptParameter("front.size.width[0]=0.08,0.5", "--param"),
              ParseSweptParameter("top.orientation.max_angle_deg=15", "--param")};
  const TuneReport r = RunTune(drawer, o, log);
  ASSERT_EQ(r.points.size(), 2u);
  // A front at least 0.5 m tall is no drawer front: nothing is found with it.
  EXPECT_EQ(r.points[1].score.success_rate, 0.0) << log.str();
  EXPECT_GE(r.points[0].score.success_rate, r.points[1].score.success_rate);
  EXPECT_EQ(r.points[0].score.snapshots_mean, 1.0);  // views per trial
  o.params = {ParseSweptParameter("back.size.width[0]=0.1", "--param")};
  try {
    RunTune(drawer, o, log);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("the template has no node 'back'"));
  }
  o.params = {ParseSweptParameter("front.size.width=0.1", "--param")};
  EXPECT_THROW(RunTune(drawer, o, log), Error);  // a list field needs an element
}

// The grid of MAXDEPTH x MaxProbValue, each point scored by `score(values)` = (success, snapshots, error).
std::vector<TunePoint> ScriptedGrid(const std::string& depths, const std::string& max_probs,
                                    const std::function<std::array<double, 3>(const std::vector<double>&)>& score) {
  std::vector<TunePoint> points;
  for (const auto& v : GridPoints({ParseSweptParameter("MAXDEPTH=" + depths, "--param"),
                                   ParseSweptParameter("MaxProbValue=" + max_probs, "--param")})) {
    TunePoint p;
    p.values = v;
    const std::array<double, 3> s = score(v);
    p.score.success_rate = s[0], p.score.snapshots_mean = s[1], p.score.error_mm_median = s[2];
    points.push_back(p);
  }
  return points;
}

TEST(TuningTest, FindsTheKnownOptimumOfAScriptedObjective) {
  // Success peaks at MAXDEPTH 4 and MaxProb 0.9; snapshots grow with depth; error falls with MaxProb.
  std::vector<TunePoint> points = ScriptedGrid("2:6", "0.7,0.8,0.9,0.95", [](const std::vector<double>& v) {
    return std::array<double, 3>{1.0 - 0.1 * std::abs(v[0] - 4) - 0.5 * std::abs(v[1] - 0.9), 3 * v[0], 10 * (1 - v[1])};
  });
  const int best = ParetoAndRecommend(points);
  ASSERT_GE(best, 0);
  EXPECT_EQ(points[best].values, (std::vector<double>{4, 0.9}));
  EXPECT_TRUE(points[best].pareto);
  // MAXDEPTH 6 at MaxProb 0.9 is dominated by MAXDEPTH 4 (worse success, more snapshots, same error).
  for (const TunePoint& p : points) {
    if (p.values == std::vector<double>{6, 0.9}) {
      EXPECT_FALSE(p.pareto);
    }
    if (p.values == std::vector<double>{2, 0.95}) {
      EXPECT_TRUE(p.pareto);  // fewest snapshots, least error
    }
  }
}

TEST(TuningTest, SettingsThatScoreAlikeAreOneDistinctPointOfTheFront) {
  // MaxProbValue changes nothing here (three settings, one score each MAXDEPTH); deeper costs
  // snapshots and buys accuracy, so the front holds three distinct points of nine settings.
  std::vector<TunePoint> points = ScriptedGrid("2:4", "0.8,0.9,0.99", [](const std::vector<double>& v) {
    return std::array<double, 3>{1, 5 + v[0], 4 - 0.5 * v[0]};
  });
  ParetoAndRecommend(points);
  EXPECT_EQ(std::count_if(points.begin(), points.end(), [](const TunePoint& p) { return p.pareto; }), 9);
  EXPECT_EQ(DistinctFrontPoints(points), 3);
  points[8].score.error_mm_median = 5;  // MAXDEPTH 4 at 0.99 is now dominated
  ParetoAndRecommend(points);
  EXPECT_FALSE(points[8].pareto);
  EXPECT_EQ(DistinctFrontPoints(points), 3);
  for (TunePoint& p : points) p.score.error_mm_median = 1;  // depth buys nothing: one point
  ParetoAndRecommend(points);
  EXPECT_EQ(DistinctFrontPoints(points), 1);
}

// The binary's output; it must succeed.
std::string Seeksim(const std::string& args) {
  const testing::CliRun r = testing::Seeksim(args);
  EXPECT_EQ(r.status, 0) << r.output;
  return r.output;
}

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

TEST(TuningTest, OneAndTwoWorkersGiveTheSameCsv) {
  const std::string dir = ::testing::TempDir() + "/tuning_test";
  std::filesystem::remove_all(dir);
  const std::string model = dir + "/model";
  Seeksim("train-cpt --samples-per-class 60 --width 320 --height 240 --out " + model);
  const std::string sweep = "tune --scenario st12_green_box --model " + model +
                            " --param MAXDEPTH=2:3 --param MinProbValue=0.1,0.95 --trials 2";
  const std::string one = Seeksim(sweep + " --out " + dir + "/one");
  const std::string two = Seeksim(sweep + " --workers 2 --out " + dir + "/two --json " + dir + "/two.json");
  EXPECT_THAT(one, ::testing::HasSubstr("recommended:"));
  // MinProbValue 0.95 >= MaxProbValue 0.9: left out and listed.
  EXPECT_THAT(one, ::testing::HasSubstr("left out: MAXDEPTH=2 MinProbValue=0.95"));
  const std::string csv = Read(dir + "/one/tune.csv");
  EXPECT_EQ(csv, Read(dir + "/two/tune.csv"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);  // header + 2 points
  const nlohmann::json j = nlohmann::json::parse(Read(dir + "/two.json"));
  EXPECT_EQ(j["workers"], 2);
  EXPECT_TRUE(j["recommended"].contains("MAXDEPTH"));
  EXPECT_GT(j["speedup"].get<double>(), 0.0);
  const int on_front = static_cast<int>(std::count_if(j["points"].begin(), j["points"].end(), [](const nlohmann::json& p) { return p["pareto"].get<bool>(); }));
  EXPECT_GE(j["front_distinct"].get<int>(), 1);
  EXPECT_LE(j["front_distinct"].get<int>(), on_front);
  EXPECT_THAT(two, ::testing::HasSubstr(" distinct point(s)"));

  // The detector's cut-offs: each point counts the CPTs again over a stored dataset.
  const std::string missing = std::string(SEEKSIM_CLI) + " tune --scenario st12_green_box --model " + model +
                              " --param colour_found=0.6,0.8 --trials 1 --out " + dir + "/nodata 2>&1";
  FILE* pipe = popen(missing.c_str(), "r");
  std::array<char, 4096> buffer;
  std::string error;
  for (size_t n; (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) error.append(buffer.data(), n);
  EXPECT_NE(pclose(pipe), 0);
  EXPECT_THAT(error, ::testing::HasSubstr("give --dataset"));
  Seeksim("generate --scenario st12_green_box --frames 8 --width 320 --height 240 --quiet --out " + dir + "/ds");
  // One value below the colour test's learned "likely" cut-off (not a valid discretization, left out)
  // and 1, valid whatever training learned.
  const double likely = nlohmann::json::parse(Read(model + "/model.json"))["thresholds"]["colour"]["likely"];
  std::ostringstream below;
  below << likely / 2;
  const std::string cut = Seeksim("tune --scenario st12_green_box --model " + model + " --dataset " + dir +
                                  "/ds --param colour_found=" + below.str() + ",1 --param hsv_lower_s=40 --trials 1 --out " +
                                  dir + "/cut");
  EXPECT_THAT(cut, ::testing::HasSubstr("left out: colour_found=" + below.str() + " hsv_lower_s=40"));
  EXPECT_THAT(cut, ::testing::HasSubstr("8 training frames for the CPTs"));
  const std::string csv2 = Read(dir + "/cut/tune.csv");
  EXPECT_EQ(std::count(csv2.begin(), csv2.end(), '\n'), 2) << csv2;  // header + the point at 1
  EXPECT_EQ(csv2.rfind("colour_found,hsv_lower_s,success_rate", 0), 0u) << csv2;
}

}  // namespace
}  // namespace seeksim::scenarios
