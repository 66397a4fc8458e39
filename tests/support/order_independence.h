#pragma once
// The property of seed 000's Algorithm 1 that both targets' suites check:
// its final matches do not depend on the checking order. (The intermediate
// sets U(s) can: an edge constraint keeps a label for s while some other
// node still holds the partner label, and whether it still does depends on
// which constraints ran first. Valid matches support each other, so they
// survive every order.)

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>

#include "detector/graph/matcher.h"

namespace seeksim::testing {

// Matches with `orders` seeded random orders, each from a graph that has forgotten its features (so each
// order computes the features it needs itself), equal those with the file order on a graph whose every
// feature was computed first.
inline void ExpectMatchesIndependentOfOrder(const detector::graph::TargetTemplates& target,
                                            const detector::graph::SceneGraph& graph, int orders, std::uint64_t seed) {
  using detector::graph::MatchResult;
  graph.nodes();
  for (int a = 0; a < graph.size(); ++a) {
    for (int b = 0; b < graph.size(); ++b) graph.edge(a, b);
  }
  const MatchResult reference = detector::graph::MatchTemplates(target, graph, detector::graph::FileOrder(target));
  ASSERT_FALSE(reference.matches.empty()) << "the property needs a frame with matches";
  std::vector<int> order = detector::graph::FileOrder(target);
  std::mt19937_64 rng(seed);
  for (int k = 0; k < orders; ++k) {
    std::shuffle(order.begin(), order.end(), rng);
    graph.ForgetFeatures();
    const MatchResult m = detector::graph::MatchTemplates(target, graph, order);
    ASSERT_EQ(m.matches.size(), reference.matches.size());
    for (size_t i = 0; i < m.matches.size(); ++i) EXPECT_EQ(m.matches[i].scene_nodes, reference.matches[i].scene_nodes);
  }
}

}  // namespace seeksim::testing
