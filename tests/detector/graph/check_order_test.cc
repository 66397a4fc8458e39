#include "detector/graph/check_order.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "sim/check.h"

namespace seeksim::detector::graph {
namespace {

// One template node with four node constraints (their geometry is not used:
// the outcomes below are recorded by hand).
TargetTemplates SingleNode() {
  return TargetTemplates::Parse(R"(
target: single
nodes:
  v:
    constraints:
      - {type: size, length: [0, 1], width: [0, 1]}
      - {type: orientation, direction: up, max_angle_deg: 10}
      - {type: location, min: [0, 0, 0], max: [1, 1, 1]}
      - {type: size, length: [0, 2], width: [0, 2]}
templates: [{nodes: [v]}]
)", "single.yaml");
}

// Scene nodes whose outcomes follow the product distribution exactly:
// constraint i fails with probability fail[i], independently of the others.
OrderTrainingSet Independent(const std::vector<int>& fail_of_4, const std::vector<double>& cost) {
  // fail_of_4[i] / 4 is the failure probability: enumerate 4^4 outcome patterns.
  RecordedFrame frame;
  frame.node.assign(4, {});
  frame.edge.assign(4, {});
  frame.node_seconds.assign(4, {});
  frame.edge_seconds.assign(4, {});
  for (int code = 0; code < 256; ++code) {
    for (int i = 0; i < 4; ++i) {
      const int digit = (code >> (2 * i)) & 3;
      frame.node[i].push_back(digit >= fail_of_4[i]);  // passes for 4 - fail of the 4 digits
      frame.node_seconds[i].push_back(static_cast<float>(cost[i]));
    }
  }
  frame.n = 256;
  OrderTrainingSet set;
  set.frames.push_back(frame);
  set.cost = cost;
  return set;
}

// Seed 000 Lemma 5.1: with one template node and independent constraints, the
// greedy order is the optimum over all 4! orders.
TEST(CheckOrderTest, GreedyEqualsOptimalOnASingleNodeWithIndependentConstraints) {
  const TargetTemplates t = SingleNode();
  for (const auto& [fail, cost] : std::vector<std::pair<std::vector<int>, std::vector<double>>>{
           {{1, 3, 2, 1}, {1e-6, 4e-6, 2e-6, 3e-7}}, {{3, 1, 1, 2}, {5e-6, 1e-6, 2e-6, 2e-6}}}) {
    const OrderTrainingSet data = Independent(fail, cost);
    const LearnedOrder greedy = MakeCheckOrderPolicy("greedy")->Learn(t, data, 1);
    const LearnedOrder optimal = MakeCheckOrderPolicy("optimal")->Learn(t, data, 1);
    EXPECT_NEAR(greedy.training_seconds, optimal.training_seconds, 1e-15);
    EXPECT_EQ(optimal.runs, 24);
    EXPECT_EQ(greedy.runs, 4 + 3 + 2 + 1);
    const LearnedOrder random = MakeCheckOrderPolicy("random")->Learn(t, data, 5);
    EXPECT_GE(random.training_seconds, optimal.training_seconds - 1e-15);
    const LearnedOrder sampling = MakeCheckOrderPolicy("sampling", 50)->Learn(t, data, 5);
    EXPECT_GE(sampling.training_seconds, optimal.training_seconds - 1e-15);
    EXPECT_EQ(sampling.runs, 50);
  }
}

TEST(CheckOrderTest, ReplayCountsChecksOnlyWhereStillNeeded) {
  const TargetTemplates t = SingleNode();
  const OrderTrainingSet data = Independent({2, 0, 0, 0}, {1, 1, 1, 1});
  // Constraint 0 first rejects half of the 256 nodes: the others see 128.
  const ReplayResult r = Replay(t, data, {0, 1, 2, 3});
  EXPECT_EQ(r.stats.checks[0], 256);
  EXPECT_EQ(r.stats.rejections[0], 128);
  EXPECT_EQ(r.stats.checks[1], 128);
  EXPECT_DOUBLE_EQ(r.modelled_seconds, 256 + 3 * 128);
  EXPECT_DOUBLE_EQ(r.stats.seconds[1], 128);
}

// A feature is charged to the first check that reads it, as the scene graph computes it then.
TEST(CheckOrderTest, ReplayChargesEachFeatureToTheFirstCheckThatReadsIt) {
  const TargetTemplates t = SingleNode();  // size (extents), orientation (plane), location (centroid), size
  OrderTrainingSet data = Independent({0, 0, 0, 0}, {1, 1, 1, 1});
  RecordedFrame& frame = data.frames[0];
  std::array<float, feature::kCount> cost{};
  cost[0] = 10, cost[1] = 100, cost[2] = 1000, cost[3] = 1e4, cost[4] = 1e5;  // centroid, plane, extents, contour, band
  frame.feature_seconds.assign(frame.n, cost);
  const double n = frame.n;
  const ReplayResult cheap_first = Replay(t, data, {2, 1, 0, 3});
  EXPECT_DOUBLE_EQ(cheap_first.stats.seconds[2], n * (1 + 10));
  EXPECT_DOUBLE_EQ(cheap_first.stats.seconds[1], n * (1 + 100));
  EXPECT_DOUBLE_EQ(cheap_first.stats.seconds[0], n * (1 + 1000));
  EXPECT_DOUBLE_EQ(cheap_first.stats.seconds[3], n * 1);
  const ReplayResult size_first = Replay(t, data, {0, 1, 2, 3});
  EXPECT_DOUBLE_EQ(size_first.stats.seconds[0], n * (1 + 10 + 100 + 1000));
  EXPECT_DOUBLE_EQ(size_first.stats.seconds[1], n * 1);
  EXPECT_DOUBLE_EQ(size_first.modelled_seconds, cheap_first.modelled_seconds);  // everything passes: same features
  // Where the location rejects half, the extents are paid for only on the other half.
  OrderTrainingSet half = Independent({0, 0, 2, 0}, {1, 1, 1, 1});
  half.frames[0].feature_seconds.assign(half.frames[0].n, cost);
  const ReplayResult rejecting = Replay(t, half, {2, 0, 1, 3});
  EXPECT_DOUBLE_EQ(rejecting.stats.seconds[0], n / 2 * (1 + 100 + 1000));
}

TEST(CheckOrderTest, OrdersRoundTripThroughJsonAndBadFilesAreNamed) {
  const TargetTemplates t = SingleNode();
  LearnedOrder o;
  o.policy = "greedy";
  o.order = {2, 0, 3, 1};
  o.runs = 10;
  o.seed = 4;
  const std::string path = ::testing::TempDir() + "/order.json";
  SaveOrder(o, t, path);
  const LearnedOrder back = LoadOrder(path, t);
  EXPECT_EQ(back.order, o.order);
  EXPECT_EQ(back.policy, "greedy");
  EXPECT_EQ(back.runs, 10);
  std::ofstream(path) << R"json({"target": "single", "order": ["size(v)", "size(v)"]})json";
  EXPECT_THROW(LoadOrder(path, t), Error);
  std::ofstream(path) << "{broken";
  EXPECT_THROW(LoadOrder(path, t), Error);
  EXPECT_THROW(LoadOrder("/no/such/order.json", t), Error);
  EXPECT_THROW(MakeCheckOrderPolicy("clever"), Error);
}

// Every registered check-order policy on shared training sets: its order is a permutation of the
// target's constraints, it is labelled with its name, it is the same from the same seed, and its
// modelled cost is its replay's and never below the optimum; and it removes the same candidates.
class CheckOrderPolicyConformance : public ::testing::TestWithParam<std::string> {};

TEST_P(CheckOrderPolicyConformance, LearnsAValidSeededOrderNoCheaperThanTheOptimum) {
  const TargetTemplates t = SingleNode();
  for (const auto& [fail, cost] : std::vector<std::pair<std::vector<int>, std::vector<double>>>{
           {{1, 3, 2, 1}, {1e-6, 4e-6, 2e-6, 3e-7}}, {{3, 1, 1, 2}, {5e-6, 1e-6, 2e-6, 2e-6}}, {{0, 0, 4, 0}, {1e-6, 1e-6, 1e-6, 1e-6}}}) {
    const OrderTrainingSet data = Independent(fail, cost);
    const auto policy = MakeCheckOrderPolicy(GetParam(), 20);
    EXPECT_EQ(policy->name(), GetParam());
    const LearnedOrder a = policy->Learn(t, data, 7);
    EXPECT_EQ(a.policy, GetParam());
    std::vector<int> sorted = a.order;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, (std::vector<int>{0, 1, 2, 3}));
    const LearnedOrder b = MakeCheckOrderPolicy(GetParam(), 20)->Learn(t, data, 7);
    EXPECT_EQ(a.order, b.order);
    EXPECT_NEAR(a.training_seconds, Replay(t, data, a.order).modelled_seconds, 1e-15);
    const LearnedOrder optimal = MakeCheckOrderPolicy("optimal")->Learn(t, data, 1);
    EXPECT_GE(a.training_seconds, optimal.training_seconds - 1e-15);
    // Whatever the order, the same candidates are removed (Algorithm 1's result does not depend on it).
    auto removed = [&](const std::vector<int>& order) {
      const CheckStats stats = Replay(t, data, order).stats;
      long n = 0;
      for (long r : stats.rejections) n += r;
      return n;
    };
    EXPECT_EQ(removed(a.order), removed(optimal.order));
  }
}

INSTANTIATE_TEST_SUITE_P(AllPolicies, CheckOrderPolicyConformance, ::testing::ValuesIn(CheckOrderPolicyNames()),
                         [](const auto& info) { return info.param; });

TEST(CheckOrderTest, AnUnknownPolicyListsTheRegisteredOnes) {
  try {
    MakeCheckOrderPolicy("annealing");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("(random, sampling, greedy, optimal)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace seeksim::detector::graph
