#include "detector/graph/kitchen_perception.h"

#include <gtest/gtest.h>

namespace seeksim::detector::graph {
namespace {

TabletopObject Cluster(double x, double y, double z) {
  TabletopObject o;
  o.size = Eigen::Vector3d(x, y, z);
  return o;
}

TEST(KitchenPerceptionTest, EachKnownObjectTakesTheClosestFreeClusterWithinTolerance) {
  const std::vector<TabletopObject> clusters = {Cluster(0.07, 0.07, 0.24), Cluster(0.09, 0.09, 0.10), Cluster(0.5, 0.5, 0.5)};
  const Eigen::Vector3d mug(0.09, 0.08, 0.10), bottle(0.07, 0.07, 0.25), pan(0.3, 0.3, 0.05);
  const std::vector<std::optional<size_t>> m = RecognizeBySize(clusters, {mug, bottle, pan});
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0], std::optional<size_t>(1));
  EXPECT_EQ(m[1], std::optional<size_t>(0));
  EXPECT_FALSE(m[2].has_value());  // nothing within 8 cm of its size
  // Two objects of one size: the second finds its cluster taken.
  const std::vector<std::optional<size_t>> twice = RecognizeBySize({Cluster(0.09, 0.08, 0.1)}, {mug, mug});
  EXPECT_EQ(twice[0], std::optional<size_t>(0));
  EXPECT_FALSE(twice[1].has_value());
}

}  // namespace
}  // namespace seeksim::detector::graph
