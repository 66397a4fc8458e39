#include "planner/region_search.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "sim/check.h"

namespace seeksim::planner {
namespace {

// A scripted analyzer: the object is at `target` (or nowhere); a region that
// contains it scores `hit` (rising with depth), any other `miss`.
class ScriptedAnalyzer final : public RegionAnalyzer {
 public:
  explicit ScriptedAnalyzer(std::optional<Eigen::Vector2d> target) : target_(target) {}
  std::string name() const override { return "scripted"; }
  std::vector<Region> looked;

 protected:
  RegionAnalysis DoAnalyze(const Region& region, const std::vector<Region>& children) override {
    looked.push_back(region);
    RegionAnalysis a;
    a.captured = true;
    a.time_s = 1.0;
    a.probability = Score(region);
    for (const Region& c : children) a.child_probabilities.push_back(Score(c));
    if (target_ && region.Contains(*target_)) {
      detector::fusion::BoxEstimate e;
      e.centre_B = Eigen::Vector3d(target_->x(), target_->y(), 0.025);
      a.location = e;
    }
    return a;
  }

 private:
  double Score(const Region& r) const {
    if (!target_ || !r.Contains(*target_)) return 0.05;
    return r.depth >= 3 ? 0.95 : 0.6;
  }
  std::optional<Eigen::Vector2d> target_;
};

TEST(RegionSearchTest, DefaultOptionsAreValid) { EXPECT_NO_THROW(SearchOptions().Validate()); }

TEST(RegionSearchTest, BestFirstDescendsTowardsTheObjectAndRespectsMaxDepth) {
  const Eigen::Vector2d target(0.4, -0.3);
  ScriptedAnalyzer analyzer(target);
  SearchOptions o;
  const SearchResult r = MakeSearchPolicy("best-first")->Run(analyzer, o);
  ASSERT_EQ(r.status, SearchStatus::kFound);
  EXPECT_NEAR(r.location->centre_B.x(), 0.4, 1e-12);
  int max_depth = 0;
  for (const Region& region : analyzer.looked) max_depth = std::max(max_depth, region.depth);
  EXPECT_EQ(max_depth, 3);
  // Order: initial regions (prior 0.125 each) until the one holding the target, then its child, then grandchild.
  const Region& last = analyzer.looked.back();
  EXPECT_EQ(last.depth, 3);
  EXPECT_TRUE(last.Contains(target));
  EXPECT_EQ(analyzer.looked[analyzer.looked.size() - 2].depth, 2);
  EXPECT_LE(r.snapshots, 4 + 2);
  // The child's side is half its parent's, grown by the margin.
  EXPECT_NEAR(analyzer.looked[analyzer.looked.size() - 2].half, 0.285 / 2 * (1 + o.margin), 1e-12);
  EXPECT_NEAR(last.half, 0.285 / 2 * (1 + o.margin) / 2 * (1 + o.margin), 1e-12);
  EXPECT_NEAR(r.time_s, r.snapshots * 1.0, 1e-9);
}

TEST(RegionSearchTest, AbsentObjectRejectsEveryInitialRegion) {
  ScriptedAnalyzer analyzer(std::nullopt);
  const SearchResult r = MakeSearchPolicy("best-first")->Run(analyzer, SearchOptions());
  EXPECT_EQ(r.status, SearchStatus::kAbsent);
  EXPECT_EQ(r.snapshots, 4);
  for (const SearchStep& s : r.steps) EXPECT_EQ(s.outcome, RegionOutcome::kRejected);
}

TEST(RegionSearchTest, BudgetsStopTheSearchAndSaySo) {
  ScriptedAnalyzer analyzer(Eigen::Vector2d(0.5, 0.5));  // in the lawnmower's last row
  SearchOptions o;
  o.max_snapshots = 2;
  const SearchResult r = MakeSearchPolicy("lawnmower")->Run(analyzer, o);
  EXPECT_EQ(r.status, SearchStatus::kBudgetExhausted);
  EXPECT_EQ(r.snapshots, 2);
  EXPECT_NE(r.message.find("snapshot budget"), std::string::npos);
  SearchOptions t;
  t.max_time_s = 3;
  ScriptedAnalyzer timed(Eigen::Vector2d(0.5, 0.5));
  const SearchResult rt = MakeSearchPolicy("random")->Run(timed, t);
  EXPECT_EQ(rt.status, SearchStatus::kBudgetExhausted);
  EXPECT_NE(rt.message.find("simulated-time budget"), std::string::npos);
}

TEST(RegionSearchTest, LawnmowerCoversTheFinestGridInBoustrophedonOrder) {
  SearchOptions o;
  const std::vector<Region> grid = FinestRegions(o);
  ASSERT_EQ(grid.size(), 64u);
  EXPECT_GT(grid[1].centre.y(), grid[0].centre.y());
  EXPECT_LT(grid[9].centre.y(), grid[8].centre.y());  // second row runs back
  ScriptedAnalyzer analyzer(Eigen::Vector2d(0.5, 0.5));
  const SearchResult r = MakeSearchPolicy("lawnmower")->Run(analyzer, o);
  EXPECT_EQ(r.status, SearchStatus::kFound);
  EXPECT_GT(r.snapshots, 50);  // the target is in the last row
}

// Conformance: every search policy finds the object wherever it is in the
// workspace, reports absence when it is not there, and names itself.
class SearchPolicyConformance : public ::testing::TestWithParam<std::string> {};

TEST_P(SearchPolicyConformance, FindsTheObjectAnywhereAndReportsAbsence) {
  const std::unique_ptr<SearchPolicy> policy = MakeSearchPolicy(GetParam());
  EXPECT_EQ(policy->name(), GetParam());
  for (const Eigen::Vector2d& target : {Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(-0.52, 0.1),
                                        Eigen::Vector2d(0.05, -0.4), Eigen::Vector2d(-0.3, -0.3)}) {
    ScriptedAnalyzer analyzer(target);
    const SearchResult r = policy->Run(analyzer, SearchOptions());
    ASSERT_EQ(r.status, SearchStatus::kFound) << target.transpose();
    EXPECT_NEAR((r.location->centre_B.head<2>() - target).norm(), 0.0, 1e-12);
    EXPECT_LE(r.snapshots, 64);
  }
  ScriptedAnalyzer nothing(std::nullopt);
  const SearchResult r = policy->Run(nothing, SearchOptions());
  EXPECT_EQ(r.status, SearchStatus::kAbsent);
  EXPECT_FALSE(r.declared_present());
}

INSTANTIATE_TEST_SUITE_P(AllPolicies, SearchPolicyConformance, ::testing::ValuesIn(SearchPolicyNames()),
                         [](const auto& info) {
                           std::string n = info.param;
                           n.erase(std::remove(n.begin(), n.end(), '-'), n.end());
                           return n;
                         });

TEST(RegionSearchTest, BadOptionsAndPolicyNamesAreErrors) {
  ScriptedAnalyzer analyzer(std::nullopt);
  SearchOptions o;
  o.min_prob = 0.95;
  EXPECT_THROW(MakeSearchPolicy("best-first")->Run(analyzer, o), Error);
  EXPECT_THROW(MakeSearchPolicy("spiral"), Error);
}

}  // namespace
}  // namespace seeksim::planner
