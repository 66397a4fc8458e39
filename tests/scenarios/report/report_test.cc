// seeksim report: the page exists, names its sections and links only images that exist.

#include "scenarios/report/report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "scenarios/trials/green_box_trial_json.h"
#include "sim/check.h"

namespace seeksim::scenarios {
namespace {

namespace fs = std::filesystem;

GreenBoxTrial Trial(int index, bool present) {
  GreenBoxTrial t;
  t.index = index;
  t.present = present;
  t.truth = Eigen::Vector3d(0.3, -0.2, 0.4);
  t.result.status = present ? planner::SearchStatus::kFound : planner::SearchStatus::kAbsent;
  t.result.snapshots = 3 + index;
  for (int k = 0; k < 3; ++k) {
    planner::SearchStep s;
    s.region.centre = Eigen::Vector2d(0.285 * (k % 2 ? 1 : -1), 0.285 * (k > 1 ? 1 : -1));
    s.region.half = Eigen::Vector2d::Constant(0.285);
    s.outcome = k == 2 && present ? planner::RegionOutcome::kFound : planner::RegionOutcome::kRejected;
    s.probability = k == 2 && present ? 0.95 : 0.02 * index;
    t.result.steps.push_back(s);
  }
  if (present) {
    detector::fusion::BoxEstimate e;
    e.centre_B = Eigen::Vector3d(0.301, -0.198, 0.025);
    t.result.location = e;
    t.error_mm = 2.2 + index;
  }
  t.success = true;
  return t;
}

TEST(ReportTest, LinksOnlyImagesItWroteAndRoundTripsTrials) {
  const fs::path dir = ::testing::TempDir() + "/report_test_" + std::to_string(getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (int i = 0; i < 4; ++i) {
    const GreenBoxTrial t = Trial(i, i % 2 == 0);
    const nlohmann::json j = TrialJson(t);
    const GreenBoxTrial back = TrialFromJson(j, "test");
    EXPECT_EQ(back.present, t.present);
    EXPECT_EQ(back.result.steps.size(), t.result.steps.size());
    EXPECT_EQ(back.result.status, t.result.status);
    char name[32];
    std::snprintf(name, sizeof name, "trial_%04d.json", i);
    std::ofstream(dir / name) << j.dump(2);
  }
  std::ofstream(dir / "tune.csv") << "MAXDEPTH,success_rate,snapshots_mean,error_mm_median,trial_errors,pareto\n"
                                  << "2,1,4.5,3.1,0,1\n3,0.9,6,2.5,0,1\n4,0.8,7,2.6,0,0\n";
  std::ostringstream log;
  const ReportResult r = WriteReport({dir.string(), 2}, log);
  ASSERT_TRUE(fs::is_regular_file(r.html));
  EXPECT_EQ(r.sections.size(), 2u);
  std::ifstream in(r.html);
  std::stringstream html;
  html << in.rdbuf();
  const std::string page = html.str();
  EXPECT_THAT(page, ::testing::HasSubstr("Pareto front"));
  const std::regex src("src=\"([^\"]+)\"");
  int links = 0;
  for (auto it = std::sregex_iterator(page.begin(), page.end(), src); it != std::sregex_iterator(); ++it, ++links) {
    EXPECT_TRUE(fs::is_regular_file(dir / (*it)[1].str())) << (*it)[1].str();
  }
  // Histogram, error CDF, two search paths, the Pareto plot (the ROC is seeksim roc's: it reruns trials).
  EXPECT_EQ(links, 5);
  EXPECT_TRUE(fs::is_regular_file(dir / "report" / "search_path_0001.png"));
  // Nothing to report is an error naming what was looked for.
  const fs::path empty = dir / "empty";
  fs::create_directories(empty);
  try {
    WriteReport({empty.string(), 1}, log);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("holds no trial_NNNN.json"));
  }
}

}  // namespace
}  // namespace seeksim::scenarios
