#include "planner/region_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/check.h"
#include "tests/support/scripted_analyzer.h"

namespace seeksim::planner {
namespace {

TEST(RegionRoiTest, AnObjectOnTheEdgeBelongsToBothNeighboursWithinTheCatchment) {
  const sim::CameraIntrinsics K = sim::CameraIntrinsics::FromFovy(45 * M_PI / 180, 640, 480);
  const Eigen::Isometry3d X_BC = LookDownPose({0.0, 0.0}, 0.8, 0.0);
  Region left, right;
  left.centre = {-0.1, 0.0};
  right.centre = {0.1, 0.0};
  left.half = right.half = Eigen::Vector2d(0.1, 0.1);
  const auto at = [&](double x, double y) {
    const auto uv = K.Project(X_BC.inverse() * Eigen::Vector3d(x, y, 0));
    return cv::Point2f(static_cast<float>(uv->x()), static_cast<float>(uv->y()));
  };
  const auto strict_left = RegionRoi(left, 0.0, K, X_BC), strict_right = RegionRoi(right, 0.0, K, X_BC);
  const auto wide_left = RegionRoi(left, 0.0, K, X_BC, 0.03), wide_right = RegionRoi(right, 0.0, K, X_BC, 0.03);
  // 1 cm right of the shared edge: only the right region holds it; within 3 cm both catch it.
  EXPECT_FALSE(strict_left.Catches(at(0.01, 0.0)));
  EXPECT_TRUE(strict_right.Catches(at(0.01, 0.0)));
  EXPECT_TRUE(wide_left.Catches(at(0.01, 0.0)));
  EXPECT_TRUE(wide_right.Catches(at(0.01, 0.0)));
  EXPECT_FALSE(wide_left.Catches(at(0.05, 0.0)));
  // The catchment leaves the footprint (what colour is counted over) as it was.
  EXPECT_EQ(wide_left.polygon, strict_left.polygon);
}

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
  // Order: the 2 x 3 initial regions (prior 0.5 / 6 each) until the one holding the target, then its
  // child, then grandchild.
  const Region& last = analyzer.looked.back();
  EXPECT_EQ(last.depth, 3);
  EXPECT_TRUE(last.Contains(target));
  EXPECT_EQ(analyzer.looked[analyzer.looked.size() - 2].depth, 2);
  EXPECT_LE(r.snapshots, 6 + 2);
  // An initial region is a third of the workspace along x and half along y; a child's sides are
  // half its parent's, grown by the margin.
  const Eigen::Vector2d initial(1.14 / 6, 1.14 / 4);
  EXPECT_NEAR((analyzer.looked.front().half - initial).norm(), 0.0, 1e-12);
  EXPECT_NEAR((analyzer.looked[analyzer.looked.size() - 2].half - initial / 2 * (1 + o.margin)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((last.half - initial / 4 * (1 + o.margin) * (1 + o.margin)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.time_s, r.snapshots * 1.0, 1e-9);
}

TEST(RegionSearchTest, EachLookIsToldWhatItSettlesAndChildrenAreAskedForOnlyWhereItSplits) {
  SearchOptions o;
  o.best_found_min_prob = 0.4;
  const Eigen::Vector2d target(0.31, -0.22);
  ScriptedAnalyzer analyzer(target);
  const SearchResult r = MakeSearchPolicy("best-first")->Run(analyzer, o);
  ASSERT_EQ(analyzer.settles.size(), analyzer.looked.size());
  int likely = 0;
  for (const SearchStep& step : r.steps) likely += step.outcome == RegionOutcome::kLikely;
  EXPECT_GT(likely, 0);
  EXPECT_EQ(analyzer.child_requests, likely);  // a rejected or found region's children are never scored
  for (size_t i = 0; i < analyzer.looked.size(); ++i) {
    const detector::fusion::Settle& settle = analyzer.settles[i];
    // The region's own prior (paper: prior / #splits, then the parent's posterior) and the cut its
    // look decides by: MinProbValue above MAXDEPTH, best_found_min_prob at it; never a FOUND, whose
    // posterior the approach starts from.
    EXPECT_DOUBLE_EQ(settle.prior, analyzer.looked[i].probability);
    EXPECT_DOUBLE_EQ(settle.below, analyzer.looked[i].depth >= o.max_depth ? 0.4 : o.min_prob);
    EXPECT_GT(settle.at_or_above, 1.0);
  }
  // A best found declared only above MaxProbValue: a look at MAXDEPTH that may be FOUND is never
  // settled below it.
  o.best_found_min_prob = 0.95;
  ScriptedAnalyzer strict(target);
  MakeSearchPolicy("best-first")->Run(strict, o);
  int deepest = 0;
  for (size_t i = 0; i < strict.looked.size(); ++i) {
    if (strict.looked[i].depth < o.max_depth) continue;
    ++deepest;
    EXPECT_DOUBLE_EQ(strict.settles[i].below, o.max_prob);
  }
  EXPECT_GT(deepest, 0);
  o.best_found_min_prob = 0.4;
  // The lawnmower's looks settle by the lower of the two cuts, with the workspace prior.
  ScriptedAnalyzer mower(target);
  MakeSearchPolicy("lawnmower")->Run(mower, o);
  ASSERT_FALSE(mower.settles.empty());
  EXPECT_DOUBLE_EQ(mower.settles.front().prior, o.prior);
  EXPECT_DOUBLE_EQ(mower.settles.front().below, o.min_prob);
  EXPECT_EQ(mower.child_requests, 0);
}

TEST(RegionSearchTest, TheApproachFramesOneRegionOfEachLevelDownToMaxDepth) {
  SearchOptions o;
  Region found = InitialSplit(o.workspace, o.initial_rows, o.initial_cols, 0.1).front();
  const Eigen::Vector2d at(-0.3, 0.2);
  for (const int max_depth : {2, 3, 4}) {
    o.max_depth = max_depth;
    const std::vector<Region> chain = ApproachRegions(found, at, o);
    ASSERT_EQ(static_cast<int>(chain.size()), max_depth - 1);
    Eigen::Vector2d half = found.half;
    for (size_t k = 0; k < chain.size(); ++k) {
      half = half / 2 * (1 + o.margin);  // a child's size at each level
      EXPECT_EQ(chain[k].depth, 2 + static_cast<int>(k));
      EXPECT_NEAR((chain[k].half - half).norm(), 0.0, 1e-12);
      EXPECT_NEAR((chain[k].centre - at).norm(), 0.0, 1e-12);
    }
  }
  // A FOUND at MAXDEPTH still gets one closer look, a level below.
  found.depth = o.max_depth;
  const std::vector<Region> one = ApproachRegions(found, at, o);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one.front().depth, o.max_depth + 1);
  // The search asks for it: the scripted target is FOUND at MAXDEPTH 3, so one approach region.
  o = SearchOptions();
  ScriptedAnalyzer analyzer(Eigen::Vector2d(0.4, -0.3));
  ASSERT_EQ(MakeSearchPolicy("best-first")->Run(analyzer, o).status, SearchStatus::kFound);
  ASSERT_EQ(analyzer.approaches.size(), 1u);
  ASSERT_EQ(analyzer.approaches.front().size(), 1u);
  EXPECT_EQ(analyzer.approaches.front().front().depth, 4);
  EXPECT_NEAR((analyzer.approaches.front().front().centre - Eigen::Vector2d(0.4, -0.3)).norm(), 0.0, 1e-12);
}

// Eq. 5 with a prior p and likelihood ratio L.
double Posterior(double prior, double ratio) { return ratio * prior / (ratio * prior + 1 - prior); }

TEST(RegionSearchTest, ThePapersRegionPriorChainsEachChildFromItsParentsPosterior) {
  const Eigen::Vector2d target(0.4, -0.3);
  SearchOptions o;
  ASSERT_EQ(o.region_prior, SearchOptions::RegionPrior::kPaper);
  ScriptedAnalyzer analyzer(target);
  const SearchResult r = MakeSearchPolicy("best-first")->Run(analyzer, o);
  ASSERT_EQ(r.status, SearchStatus::kFound);
  const size_t n = r.steps.size();
  ASSERT_GE(n, 3u);
  // The initial region holding the target starts at 0.5 / 6; its child was tagged with the posterior of
  // its part of the parent's image under the parent's posterior, and so on down.
  const double p1 = Posterior(0.5 / 6, 4), tag2 = Posterior(p1, 4), p2 = Posterior(tag2, 4), tag3 = Posterior(p2, 20);
  EXPECT_NEAR(r.steps[n - 3].probability, p1, 1e-12);
  EXPECT_NEAR(r.steps[n - 2].probability, p2, 1e-12);
  EXPECT_NEAR(r.steps[n - 1].probability, Posterior(tag3, 20), 1e-12);
  // A region without the target is rejected from its own prior share.
  EXPECT_NEAR(r.steps.front().probability, n > 3 ? Posterior(0.5 / 6, 0.05) : p1, 1e-12);

  SearchOptions fixed = o;
  fixed.region_prior = SearchOptions::RegionPrior::kFixed;
  ScriptedAnalyzer again(target);
  const SearchResult f = MakeSearchPolicy("best-first")->Run(again, fixed);
  ASSERT_EQ(f.status, SearchStatus::kFound);
  const size_t m = f.steps.size();
  EXPECT_NEAR(f.steps[m - 3].probability, Posterior(0.5, 4), 1e-12);
  EXPECT_NEAR(f.steps[m - 2].probability, Posterior(0.5, 4), 1e-12);
  EXPECT_NEAR(f.steps[m - 1].probability, Posterior(0.5, 20), 1e-12);
}

TEST(RegionSearchTest, WithoutFoundAtMaxDepthTheSearchEndsOnTheBestFound) {
  const Eigen::Vector2d target(0.4, -0.3);
  SearchOptions o;
  o.found_at_max_depth = false;
  ScriptedAnalyzer analyzer(target);
  const SearchResult r = MakeSearchPolicy("best-first")->Run(analyzer, o);
  EXPECT_EQ(r.status, SearchStatus::kBestFound);
  EXPECT_TRUE(r.declared_present());
  for (const SearchStep& s : r.steps) EXPECT_NE(s.outcome, RegionOutcome::kFound);
  EXPECT_NEAR((r.location->centre_B.head<2>() - target).norm(), 0.0, 1e-12);
  // It went on looking after the deepest region held the target.
  ScriptedAnalyzer stopping(target);
  EXPECT_GT(r.snapshots, MakeSearchPolicy("best-first")->Run(stopping, SearchOptions()).snapshots);
}

TEST(RegionSearchTest, AFoundTheApproachDoubtsIsJudgedAgainAsALook) {
  const Eigen::Vector2d target(0.4, -0.3);
  SearchOptions o;
  o.max_prob = 0.6;  // the scripted depth-1 ratio of 4 on the paper's prior 0.5 / 6 gives 0.27; its children more
  // Doubt that leaves the posterior between MinProbValue and MaxProbValue: LIKELY again, split, and the
  // child holding the target is FOUND and confirmed.
  ScriptedAnalyzer doubted(target);
  doubted.approach_evidence = {{0.2, 1.0}};
  const SearchResult r = MakeSearchPolicy("best-first")->Run(doubted, o);
  ASSERT_EQ(r.status, SearchStatus::kFound);
  EXPECT_EQ(r.rejected_on_approach, 1);
  ASSERT_EQ(doubted.approaches.size(), 2u);
  const auto likely_again = std::find_if(r.steps.begin(), r.steps.end(), [](const SearchStep& s) {
    return s.message.find("not confirmed on approach") != std::string::npos;
  });
  ASSERT_NE(likely_again, r.steps.end());
  EXPECT_EQ(likely_again->outcome, RegionOutcome::kLikely);
  EXPECT_GT(likely_again->probability, o.min_prob);
  EXPECT_LT(likely_again->probability, o.max_prob);
  EXPECT_GT(r.steps.back().region.depth, likely_again->region.depth);  // its child was FOUND
  // Doubt that takes it below MinProbValue rejects it on approach: it is dropped, not split (an
  // overlapping sibling holding the target may still be FOUND).
  ScriptedAnalyzer refuted(target);
  refuted.approach_evidence = {{1e-4, 1.0}};
  const SearchResult gone = MakeSearchPolicy("best-first")->Run(refuted, o);
  EXPECT_EQ(gone.rejected_on_approach, 1);
  const auto rejected = std::find_if(gone.steps.begin(), gone.steps.end(), [](const SearchStep& s) {
    return s.message.find("not confirmed on approach") != std::string::npos;
  });
  ASSERT_NE(rejected, gone.steps.end());
  EXPECT_EQ(rejected->outcome, RegionOutcome::kRejected);
  EXPECT_LT(rejected->probability, o.min_prob);
  for (const SearchStep& s : gone.steps) EXPECT_NE(s.region.parent, rejected->region.id);  // no child of it was looked at
}

TEST(RegionSearchTest, WithoutConfirmationTheApproachRefinesTheFoundButNeverQuestionsIt) {
  // Section 7 read literally (confirm_on_approach false): the approach's views refine where the box is;
  // the FOUND stands at the posterior that found it, however much the views doubt it.
  const Eigen::Vector2d target(0.4, -0.3);
  SearchOptions o;
  o.max_prob = 0.6;
  o.confirm_on_approach = false;
  ScriptedAnalyzer refuted(target);
  refuted.approach_evidence = {{1e-4, 1.0}};
  const SearchResult r = MakeSearchPolicy("best-first")->Run(refuted, o);
  ASSERT_EQ(r.status, SearchStatus::kFound);
  EXPECT_EQ(r.rejected_on_approach, 0);
  ASSERT_EQ(refuted.approaches.size(), 1u);  // it approached once, to refine
  EXPECT_GE(r.probability, o.max_prob);
  // With confirmation (the default) the same doubt rejects that FOUND.
  o.confirm_on_approach = true;
  ScriptedAnalyzer confirming(target);
  confirming.approach_evidence = {{1e-4, 1.0}};
  EXPECT_EQ(MakeSearchPolicy("best-first")->Run(confirming, o).rejected_on_approach, 1);
}

TEST(RegionSearchTest, ABestFoundBelowItsThresholdEndsAbsent) {
  const Eigen::Vector2d target(0.4, -0.3);
  SearchOptions o;
  o.found_at_max_depth = false;
  ScriptedAnalyzer first(target);
  const SearchResult found = MakeSearchPolicy("best-first")->Run(first, o);
  ASSERT_EQ(found.status, SearchStatus::kBestFound);
  o.best_found_min_prob = found.probability;  // at the threshold: declared
  ScriptedAnalyzer at(target);
  EXPECT_EQ(MakeSearchPolicy("best-first")->Run(at, o).status, SearchStatus::kBestFound);
  o.best_found_min_prob = std::nextafter(found.probability, 1.0);  // just above it: absent, after the same looks
  ScriptedAnalyzer above(target);
  const SearchResult absent = MakeSearchPolicy("best-first")->Run(above, o);
  EXPECT_EQ(absent.status, SearchStatus::kAbsent);
  EXPECT_FALSE(absent.location.has_value());
  EXPECT_EQ(absent.snapshots, found.snapshots);
  o.best_found_min_prob = 1.5;
  EXPECT_THROW(o.Validate(), Error);
}

TEST(RegionSearchTest, RejectScopeSearchEndsOnTheFirstRejection) {
  const Eigen::Vector2d target(0.4, 0.3);  // in the last initial region, not the first
  SearchOptions o;
  o.reject = SearchOptions::Reject::kSearch;
  ScriptedAnalyzer analyzer(target);
  const SearchResult r = MakeSearchPolicy("best-first")->Run(analyzer, o);
  EXPECT_EQ(r.status, SearchStatus::kAbsent);
  EXPECT_EQ(r.snapshots, 1);
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_EQ(r.steps[0].outcome, RegionOutcome::kRejected);
  ScriptedAnalyzer dropping(target);
  EXPECT_EQ(MakeSearchPolicy("best-first")->Run(dropping, SearchOptions()).status, SearchStatus::kFound);
}

TEST(RegionSearchTest, TheInitialSplitSetsTheFirstLooks) {
  for (const auto& [rows, cols] : {std::pair{1, 1}, std::pair{2, 3}, std::pair{3, 2}, std::pair{4, 4}}) {
    SearchOptions o;
    o.initial_rows = rows;
    o.initial_cols = cols;
    ScriptedAnalyzer analyzer(std::nullopt);
    const SearchResult r = MakeSearchPolicy("best-first")->Run(analyzer, o);
    EXPECT_EQ(r.status, SearchStatus::kAbsent);
    EXPECT_EQ(r.snapshots, rows * cols) << rows << " x " << cols;
    EXPECT_NEAR(analyzer.looked.front().half.x(), 1.14 / cols / 2, 1e-12);
    EXPECT_NEAR(analyzer.looked.front().half.y(), 1.14 / rows / 2, 1e-12);
  }
}

TEST(RegionSearchTest, AbsentObjectRejectsEveryInitialRegion) {
  ScriptedAnalyzer analyzer(std::nullopt);
  const SearchResult r = MakeSearchPolicy("best-first")->Run(analyzer, SearchOptions());
  EXPECT_EQ(r.status, SearchStatus::kAbsent);
  EXPECT_EQ(r.snapshots, 6);  // the paper's 6 images when the object is not there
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

// Every frame lost: the retries count against the budget, which is checked before each of them.
class LosingAnalyzer final : public RegionAnalyzer {
 public:
  std::string name() const override { return "losing"; }
  int looks = 0;

 protected:
  std::vector<detector::fusion::Evidence> DoChildEvidence(const std::vector<Region>&) override { return {}; }
  RegionAnalysis DoAnalyze(const Region&, const detector::fusion::Settle&) override {
    ++looks;
    RegionAnalysis a;
    a.lost = true;
    a.message = "frame lost (injected fault)";
    a.time_s = 1.0;
    return a;
  }
};

TEST(RegionSearchTest, RetriesNeverRunPastTheBudget) {
  for (const char* policy : {"best-first", "lawnmower"}) {
    LosingAnalyzer analyzer;
    SearchOptions o;
    o.max_snapshots = 3;
    o.view_retries = 4;
    const SearchResult r = MakeSearchPolicy(policy)->Run(analyzer, o);
    EXPECT_EQ(r.status, SearchStatus::kBudgetExhausted) << policy;
    EXPECT_EQ(analyzer.looks, 3) << policy;
    EXPECT_EQ(r.snapshots, 3) << policy;
  }
  SearchOptions wall;
  wall.max_wall_s = 1e-9;  // spent before the first look
  LosingAnalyzer analyzer;
  const SearchResult r = MakeSearchPolicy("best-first")->Run(analyzer, wall);
  EXPECT_EQ(r.status, SearchStatus::kBudgetExhausted);
  EXPECT_NE(r.message.find("wall-clock budget"), std::string::npos);
  EXPECT_EQ(analyzer.looks, 0);
}

TEST(RegionSearchTest, LawnmowerCoversTheFinestGridInBoustrophedonOrder) {
  SearchOptions o;
  o.max_snapshots = 200;
  const std::vector<Region> grid = FinestRegions(o);
  ASSERT_EQ(grid.size(), 96u);  // (2 x 4) x (3 x 4)
  EXPECT_GT(grid[1].centre.y(), grid[0].centre.y());
  EXPECT_LT(grid[9].centre.y(), grid[8].centre.y());  // second row of 8 runs back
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
    SearchOptions o;
    o.max_snapshots = 200;
    const SearchResult r = policy->Run(analyzer, o);
    ASSERT_EQ(r.status, SearchStatus::kFound) << target.transpose();
    EXPECT_NEAR((r.location->centre_B.head<2>() - target).norm(), 0.0, 1e-12);
    EXPECT_LE(r.snapshots, 96);
  }
  ScriptedAnalyzer nothing(std::nullopt);
  SearchOptions all;
  all.max_snapshots = 200;  // the exhaustive policies look at all 96 finest regions
  const SearchResult r = policy->Run(nothing, all);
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
  SearchOptions split;
  split.initial_cols = 0;
  EXPECT_THROW(MakeSearchPolicy("best-first")->Run(analyzer, split), Error);
  SearchOptions o2;
  EXPECT_THROW(SearchOptionsSchema().Set(o2, "region_prior", "flat", "--region-prior"), Error);
  EXPECT_THROW(SearchOptionsSchema().Set(o2, "reject", "all", "--reject"), Error);
  SearchOptionsSchema().Set(o2, "region_prior", "fixed", "--region-prior");
  SearchOptionsSchema().Set(o2, "reject", "search", "--reject");
  EXPECT_EQ(o2.region_prior, SearchOptions::RegionPrior::kFixed);
  EXPECT_EQ(o2.reject, SearchOptions::Reject::kSearch);
}

}  // namespace
}  // namespace seeksim::planner
