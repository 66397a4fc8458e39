#include "planner/search_episode.h"

#include <gtest/gtest.h>

#include "planner/region_search.h"
#include "sim/check.h"
#include "tests/support/scripted_analyzer.h"

namespace seeksim::planner {
namespace {

void ExpectSameSearch(const SearchResult& a, const SearchResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.snapshots, b.snapshots);
  EXPECT_DOUBLE_EQ(a.probability, b.probability);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].outcome, b.steps[i].outcome) << i;
    EXPECT_EQ(a.steps[i].region.centre, b.steps[i].region.centre) << i;
    EXPECT_EQ(a.steps[i].region.id, b.steps[i].region.id) << i;
  }
}

TEST(SearchEpisodeTest, StartsWithTheInitialSplitInItsOrder) {
  ScriptedAnalyzer analyzer(std::nullopt);
  const SearchOptions o;
  const SearchEpisode e(analyzer, o);
  ASSERT_EQ(e.open().size(), static_cast<size_t>(o.initial_rows * o.initial_cols));
  for (size_t i = 0; i < e.open().size(); ++i) {
    EXPECT_EQ(e.open()[i].depth, 1);
    EXPECT_DOUBLE_EQ(e.open()[i].probability, o.prior / static_cast<double>(e.open().size()));
    if (i > 0) {
      EXPECT_LT(e.open()[i - 1].id, e.open()[i].id);
    }
  }
  EXPECT_FALSE(e.done());
  EXPECT_EQ(e.last_look(), nullptr);
}

TEST(SearchEpisodeTest, ALikelyLookOpensItsFourChildrenWithThePosteriorsOfTheirParts) {
  const Eigen::Vector2d target(0.3, 0.2);
  ScriptedAnalyzer analyzer(target);
  SearchOptions o;
  o.found_at_max_depth = false;
  SearchEpisode e(analyzer, o);
  size_t hit = 0;
  while (!e.open()[hit].Contains(target)) ++hit;
  e.Look(hit);
  ASSERT_EQ(e.result().steps.size(), 1u);
  EXPECT_EQ(e.result().steps[0].outcome, RegionOutcome::kLikely);
  const size_t initial = static_cast<size_t>(o.initial_rows * o.initial_cols);
  ASSERT_EQ(e.open().size(), initial - 1 + 4);  // the region looked at is closed, its children opened after the rest
  const double p = e.result().steps[0].probability;
  for (size_t c = initial - 1; c < initial + 3; ++c) {
    const Region& child = e.open()[c];
    EXPECT_EQ(child.depth, 2);
    EXPECT_EQ(child.parent, e.result().steps[0].region.id);
    const double ratio = ScriptedAnalyzer::Ratio(child.Contains(target), 2);
    const detector::fusion::Evidence evidence{ratio, 1.0};
    EXPECT_DOUBLE_EQ(child.probability, evidence.Posterior(p));
  }
  ASSERT_NE(e.last_look(), nullptr);
  EXPECT_TRUE(e.last_look()->captured);
}

TEST(SearchEpisodeTest, ThePolicyOfAFunctionChoosingTheLikeliestIsBestFirst) {
  for (const std::optional<Eigen::Vector2d>& target : {std::optional<Eigen::Vector2d>({0.4, -0.3}), std::optional<Eigen::Vector2d>()}) {
    SearchOptions o;
    ScriptedAnalyzer a(target), b(target);
    const SearchResult cpp = MakeSearchPolicy("best-first")->Run(a, o);
    FunctionPolicy mine("mine", [](const SearchEpisode& e) { return SearchAction::Look(LikeliestOpen(e.open())); });
    ExpectSameSearch(cpp, mine.Run(b, o));
    EXPECT_EQ(a.looked.size(), b.looked.size());
  }
}

TEST(SearchEpisodeTest, DeclaringEndsTheSearch) {
  const Eigen::Vector2d target(0.4, -0.3);
  ScriptedAnalyzer analyzer(target);
  SearchOptions o;
  {
    SearchEpisode e(analyzer, o);
    e.Declare(false);
    EXPECT_TRUE(e.done());
    EXPECT_EQ(e.result().status, SearchStatus::kAbsent);
    EXPECT_EQ(e.result().snapshots, 0);
    EXPECT_TRUE(e.open().empty());
    EXPECT_THROW(e.Look(0), Error);
    EXPECT_THROW(e.Declare(true), Error);
  }
  {
    // Present: the likeliest located look so far, at any depth.
    SearchEpisode e(analyzer, o);
    size_t hit = 0;
    while (!e.open()[hit].Contains(target)) ++hit;
    e.Look(hit == 0 ? 1 : 0);  // a miss: nothing located
    hit = 0;
    while (!e.open()[hit].Contains(target)) ++hit;
    e.Look(hit);
    e.Act(SearchAction::DeclarePresent());
    EXPECT_EQ(e.result().status, SearchStatus::kBestFound);
    ASSERT_TRUE(e.result().location);
    EXPECT_NEAR(e.result().location->centre_B.x(), target.x(), 1e-12);
    EXPECT_DOUBLE_EQ(e.result().probability, e.result().steps.back().probability);
  }
  {
    SearchEpisode e(analyzer, o);
    e.Declare(true);  // nothing located: absent
    EXPECT_EQ(e.result().status, SearchStatus::kAbsent);
  }
}

TEST(SearchEpisodeTest, ARegionThatIsNotOpenIsAnError) {
  ScriptedAnalyzer analyzer(std::nullopt);
  SearchOptions o;
  SearchEpisode e(analyzer, o);
  EXPECT_THROW(e.Look(e.open().size()), Error);
  EXPECT_FALSE(e.done());
  EXPECT_TRUE(analyzer.looked.empty());
}

TEST(SearchEpisodeTest, TheSearchEndsAsSoonAsItsBudgetIsSpent) {
  ScriptedAnalyzer analyzer(std::nullopt);
  SearchOptions o;
  o.max_snapshots = 2;
  SearchEpisode e(analyzer, o);
  e.Look(0);
  EXPECT_FALSE(e.done());
  e.Look(0);
  EXPECT_TRUE(e.done());
  EXPECT_EQ(e.result().status, SearchStatus::kBudgetExhausted);
  EXPECT_EQ(e.result().snapshots, 2);
}

TEST(SearchEpisodeTest, TheFinestLayoutIsTheLawnmowers) {
  const Eigen::Vector2d target(-0.2, 0.35);
  SearchOptions o;
  ScriptedAnalyzer a(target), b(target);
  const SearchResult mower = MakeSearchPolicy("lawnmower")->Run(a, o);
  SearchEpisode e(b, o, SearchEpisode::Layout::kFinest, FinestRegions(o));
  EXPECT_EQ(e.open().size(), FinestRegions(o).size());
  while (!e.done()) e.Look(0);
  ExpectSameSearch(mower, e.result());
  EXPECT_THROW(SearchEpisode(b, o, SearchEpisode::Layout::kFinest), Error);
}

}  // namespace
}  // namespace seeksim::planner
