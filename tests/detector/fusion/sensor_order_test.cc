#include "detector/fusion/sensor_order.h"

#include <gtest/gtest.h>

#include <random>

#include "sim/check.h"

namespace seeksim::detector::fusion {
namespace {

// Samples whose sensor s reads a high level (Likely or Found) where it agrees with the class, with
// probability reliability[s], else a low one; texture unread in one of seven.
std::vector<SensorSample> Samples(std::mt19937_64& rng, const std::array<double, kNumSensors>& reliability,
                                  const std::array<double, kNumSensors>& seconds, int n = 600) {
  std::vector<SensorSample> samples;
  std::uniform_int_distribution<int> high(2, 3), low(0, 1);
  std::bernoulli_distribution half(0.5);
  for (int i = 0; i < n; ++i) {
    SensorSample x;
    x.present = half(rng);
    for (int s = 0; s < kNumSensors; ++s) {
      const bool agrees = std::bernoulli_distribution(reliability[s])(rng);
      x.observation.levels[s] = Level(x.present == agrees ? high(rng) : low(rng));
    }
    x.observation.read[2] = i % 7 != 0;
    x.seconds = seconds;
    samples.push_back(x);
  }
  return samples;
}

BayesNet Trained(const std::vector<SensorSample>& samples) {
  BayesNet net(0.5, 1.0);
  for (const SensorSample& x : samples) net.Count(x.observation, x.present);
  return net;
}

TEST(EvidenceBoundsTest, EveryReadingOfThePendingSensorsLiesBetweenTheBounds) {
  std::mt19937_64 rng(3);
  const BayesNet net = Trained(Samples(rng, {0.6, 0.95, 0.8}, {}));
  for (int c = 0; c < kNumLevels; ++c) {
    for (int pending_mask = 0; pending_mask < 4; ++pending_mask) {
      Observation seen;
      seen.levels[0] = Level(c);
      const std::array<bool, kNumSensors> pending{false, (pending_mask & 1) != 0, (pending_mask & 2) != 0};
      seen.read = {true, !pending[1], !pending[2]};
      const auto [low, high] = net.EvidenceBounds(seen, pending);
      const double lo = low.Posterior(0.3), hi = high.Posterior(0.3);
      EXPECT_LE(lo, hi);
      // Left out, the pending sensors give a posterior between the bounds too.
      const double marginal = net.Likelihoods(seen).Posterior(0.3);
      EXPECT_LE(lo, marginal + 1e-12);
      EXPECT_GE(hi, marginal - 1e-12);
      for (int s = 0; s < kNumLevels; ++s) {
        for (int t = 0; t < kNumLevels; ++t) {
          for (bool texture_read : {true, false}) {
            Observation whole = seen;
            if (pending[1]) whole.levels[1] = Level(s), whole.read[1] = true;
            if (pending[2]) whole.levels[2] = Level(t), whole.read[2] = texture_read;
            const double p = net.Posterior(whole, 0.3);
            EXPECT_GE(p, lo - 1e-12);
            EXPECT_LE(p, hi + 1e-12);
          }
        }
      }
    }
  }
  // Nothing pending: both bounds are the observation's own evidence.
  Observation all;
  all.levels = {Level::kFound, Level::kLikely, Level::kRejected};
  const auto [low, high] = net.EvidenceBounds(all, {false, false, false});
  EXPECT_DOUBLE_EQ(low.Posterior(0.5), net.Posterior(all, 0.5));
  EXPECT_DOUBLE_EQ(high.Posterior(0.5), net.Posterior(all, 0.5));
}

TEST(SensorOrderTest, AlgorithmTwoPutsTheSensorThatSettlesMostPerSecondFirst) {
  std::mt19937_64 rng(5);
  const Settle settle{0.5, 0.1, 0.9};
  // Three sensors as reliable: a look is settled once colour and one more agree.
  const BayesNet net = Trained(Samples(rng, {0.95, 0.95, 0.95}, {}));
  // Shape the cheaper: it goes first; texture the cheaper: texture.
  const std::vector<SensorSample> even = Samples(rng, {0.95, 0.95, 0.95}, {0.001, 0.002, 0.010});
  const SensorOrder o = LearnSensorOrder(net, even, settle);
  EXPECT_EQ(o.policy, "greedy");
  EXPECT_EQ(o.sensors[0], Sensor::kColour);
  EXPECT_EQ(o.sensors[1], Sensor::kShape) << o.Names();
  EXPECT_GT(o.replay.settled_early, 0);
  EXPECT_LT(o.replay.seconds, o.replay.all_seconds);
  EXPECT_EQ(o.replay.changed, 0);  // the bounds never let a skipped sensor change a decision
  const SensorOrder dear = LearnSensorOrder(net, Samples(rng, {0.95, 0.95, 0.95}, {0.001, 0.010, 0.002}), settle);
  EXPECT_EQ(dear.sensors[1], Sensor::kTexture) << dear.Names();
  // A sensor that settles nothing alone goes last however cheap it is.
  const std::vector<SensorSample> weak = Samples(rng, {0.95, 0.95, 0.55}, {0.001, 0.010, 0.0001});
  EXPECT_EQ(LearnSensorOrder(Trained(weak), weak, settle).sensors[1], Sensor::kShape);
  // The learned order costs no more on its samples than the other one.
  const SensorReplay other = ReplaySensorOrder(net, even, {Sensor::kColour, Sensor::kTexture, Sensor::kShape}, settle);
  EXPECT_LE(o.replay.seconds, other.seconds);
  // A rule that never settles reads everything.
  const SensorReplay never = ReplaySensorOrder(net, even, o.sensors, Settle{});
  EXPECT_EQ(never.settled_early, 0);
  EXPECT_DOUBLE_EQ(never.seconds, never.all_seconds);
  EXPECT_THROW(LearnSensorOrder(net, {}, settle), Error);
  EXPECT_THROW(ReplaySensorOrder(net, even, {Sensor::kShape, Sensor::kColour, Sensor::kTexture}, settle), Error);
}

TEST(SensorOrderTest, ItsJsonRoundTripsAndBadFieldsAreNamed) {
  std::mt19937_64 rng(7);
  const std::vector<SensorSample> samples = Samples(rng, {0.95, 0.95, 0.95}, {0.001, 0.010, 0.002});
  const SensorOrder o = LearnSensorOrder(Trained(samples), samples, {0.4, 0.1, 0.9});
  const SensorOrder back = SensorOrder::FromJson(o.ToJson(), "model.json");
  EXPECT_EQ(back.sensors, o.sensors);
  EXPECT_EQ(back.policy, "greedy");
  EXPECT_DOUBLE_EQ(back.settle.prior, 0.4);
  auto message = [](const nlohmann::json& j) {
    try {
      SensorOrder::FromJson(j, "m.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  nlohmann::json j = o.ToJson();
  j["order"] = {"shape", "colour", "texture"};
  EXPECT_NE(message(j).find("must begin with colour"), std::string::npos) << message(j);
  j["order"] = {"colour", "shape", "shape"};
  EXPECT_NE(message(j).find("twice"), std::string::npos) << message(j);
  j["order"] = {"colour", "shape", "smell"};
  EXPECT_NE(message(j).find("order[2]"), std::string::npos) << message(j);
  j = o.ToJson();
  j["policy"] = "psychic";
  EXPECT_NE(message(j).find("policy"), std::string::npos) << message(j);
  j = o.ToJson();
  j["extra"] = 1;
  EXPECT_NE(message(j).find("extra"), std::string::npos) << message(j);
}

}  // namespace
}  // namespace seeksim::detector::fusion
