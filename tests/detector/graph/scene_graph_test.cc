#include "detector/graph/scene_graph.h"

#include <gtest/gtest.h>

#include <cmath>

#include "detector/graph/matcher.h"
#include "sim/world.h"
#include "tests/support/baxter_view.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::detector::graph {
namespace {

class SceneGraphTest : public testing::MujocoTest {
 protected:
  // The Baxter's home view of the drawer cabinet, Xtion noise.
  static SceneGraph DrawerGraph() {
    sim::World world = sim::World::FromFile(testing::ScenePath("baxter_drawer"));
    return SceneGraph::Build(testing::MoveToHomeViewAndRender(world, [](sim::World&) {}, 7));
  }
  static int Solid(const SceneGraph& g) {  // surfaces with a plane (3 points or more)
    int n = 0;
    for (int s = 0; s < g.size(); ++s) n += g.node(s, 0).points_B.size() >= 3;
    return n;
  }
};

constexpr int kCentroid = 0, kPlane = 1, kExtents = 2, kContour = 3, kBand = 4;  // bit indices of feature::

TEST_F(SceneGraphTest, AFeatureIsComputedOnceAndOnlyWhenAsked) {
  const SceneGraph g = DrawerGraph();
  ASSERT_GT(Solid(g), 5);
  for (long c : g.feature_counts().node) EXPECT_EQ(c, 0);
  int s = 0;
  while (g.node(s, 0).points_B.size() < 3) ++s;
  EXPECT_TRUE(std::isnan(g.node(s, 0).normal_B.x())) << "not computed yet";
  g.node(s, feature::kCentroid);
  EXPECT_EQ(g.feature_counts().node[kCentroid], 1);
  EXPECT_EQ(g.feature_counts().node[kPlane], 0);
  // The extents bring the plane (and reuse the centroid); asking again computes nothing.
  for (int k = 0; k < 2; ++k) g.node(s, feature::kExtents);
  EXPECT_EQ(g.feature_counts().node[kCentroid], 1);
  EXPECT_EQ(g.feature_counts().node[kPlane], 1);
  EXPECT_EQ(g.feature_counts().node[kExtents], 1);
  EXPECT_EQ(g.feature_counts().node[kContour], 0);
  EXPECT_NEAR(g.node(s, 0).normal_B.norm(), 1, 1e-9);
  // Every surface, twice: each feature once per solid surface.
  for (int k = 0; k < 2; ++k) g.nodes();
  for (long c : g.feature_counts().node) EXPECT_EQ(c, Solid(g));
  // A pair's adjacency is measured once, whichever way round it is asked.
  long measured = 0;
  for (int a = 0; a < g.size(); ++a) {
    for (int b = 0; b < g.size(); ++b) {
      if (a != b && g.MayTouch(a, b)) measured += a < b;
      EXPECT_EQ(g.edge(a, b).adjacent, g.edge(b, a).adjacent);
    }
  }
  EXPECT_EQ(g.feature_counts().adjacency, measured);
  EXPECT_GT(measured, 0);
  g.ForgetFeatures();
  EXPECT_EQ(g.feature_counts().adjacency, 0);
  EXPECT_TRUE(std::isnan(g.node(s, 0).centroid_B.x()));
}

// A surface that fails its first constraint gets no feature that only later constraints read.
TEST_F(SceneGraphTest, ASurfaceRejectedEarlyCostsOnlyItsFirstCheck) {
  const SceneGraph g = DrawerGraph();
  const TargetTemplates t = TargetTemplates::Parse(R"(
target: flat_board
nodes:
  v:
    constraints:
      - {type: orientation, direction: up, max_angle_deg: 15}
      - {type: size, length: [0.3, 0.7], width: [0.25, 0.6]}
      - {type: rectangle, min_fill: 0.8, min_rectangularity: 0.8, occluder_distance: 0.02}
templates: [{nodes: [v]}]
)", "flat_board.yaml");
  const MatchResult m = MatchTemplates(t, g, {0, 1, 2});
  const FeatureCounts& c = g.feature_counts();
  EXPECT_EQ(c.node[kPlane], Solid(g));
  // Size was checked only where the orientation passed, the rectangle only where the size did.
  EXPECT_EQ(c.node[kExtents], m.stats.checks[1]);
  EXPECT_EQ(c.node[kContour], m.stats.checks[2]);
  EXPECT_LT(m.stats.checks[1], Solid(g)) << "the test needs surfaces that fail the orientation";
  EXPECT_LT(m.stats.checks[2], m.stats.checks[1]) << "and surfaces that fail the size";
  EXPECT_EQ(c.node[kBand], 0);
  EXPECT_EQ(c.adjacency, 0);
  // The same order from a graph that computed everything first gives the same result.
  g.nodes();
  EXPECT_EQ(MatchTemplates(t, g, {0, 1, 2}).candidates, m.candidates);
}

// The edges measured on demand are those of measuring every pair, in any order.
TEST_F(SceneGraphTest, AdjacencyOnDemandDoesNotDependOnWhatWasAskedBefore) {
  const SceneGraph g = DrawerGraph();
  std::vector<SurfaceEdge> forward;
  for (int a = 0; a < g.size(); ++a) {
    for (int b = 0; b < g.size(); ++b) forward.push_back(g.edge(a, b));
  }
  g.ForgetFeatures();
  int adjacent = 0;
  for (int a = g.size() - 1; a >= 0; --a) {
    for (int b = g.size() - 1; b >= 0; --b) {
      const SurfaceEdge& e = g.edge(b, a);
      const SurfaceEdge& f = forward[b * g.size() + a];
      EXPECT_EQ(e.adjacent, f.adjacent) << a << "-" << b;
      EXPECT_DOUBLE_EQ(e.shared_boundary, f.shared_boundary) << a << "-" << b;
      adjacent += e.adjacent;
    }
  }
  EXPECT_GT(adjacent, 0);
}

}  // namespace
}  // namespace seeksim::detector::graph
