#include "detector/fusion/bayes_net.h"

#include <gtest/gtest.h>

#include "sim/check.h"

namespace seeksim::detector::fusion {
namespace {

Observation Obs(Level c, Level s, Level t) { return Observation{{c, s, t}}; }

TEST(BayesNetTest, CountsAndRowNormalizationWithoutSmoothing) {
  BayesNet net(0.5, /*laplace=*/0.0);
  net.Count(Obs(Level::kFound, Level::kLikely, Level::kFound), true);
  net.Count(Obs(Level::kFound, Level::kFound, Level::kFound), true);
  net.Count(Obs(Level::kLikely, Level::kFound, Level::kUnlikely), true);
  net.Count(Obs(Level::kRejected, Level::kRejected, Level::kRejected), false);
  EXPECT_EQ(net.counts()[0][1][3], 2);
  EXPECT_EQ(net.counts()[0][1][2], 1);
  EXPECT_DOUBLE_EQ(net.Likelihood(Sensor::kColour, Level::kFound, true), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(net.Likelihood(Sensor::kColour, Level::kFound, false), 0.0);
  double row = 0;
  for (int l = 0; l < kNumLevels; ++l) row += net.Likelihood(Sensor::kShape, static_cast<Level>(l), true);
  EXPECT_DOUBLE_EQ(row, 1.0);
}

TEST(BayesNetTest, PosteriorIsEquationFiveByHand) {
  BayesNet net(0.5, 1.0);
  // Colour: present counts {0,1,2,7}, absent {6,2,1,1}; shape and texture the same shape.
  const int present[4] = {0, 1, 2, 7}, absent[4] = {6, 2, 1, 1};
  for (int l = 0; l < 4; ++l) {
    for (int k = 0; k < present[l]; ++k) net.Count(Obs(Level(l), Level(l), Level(l)), true);
    for (int k = 0; k < absent[l]; ++k) net.Count(Obs(Level(l), Level(l), Level(l)), false);
  }
  // With add-one smoothing: p(Found|T) = 8/14, p(Found|F) = 2/14; p(Likely|T) = 3/14, p(Likely|F) = 2/14.
  const double pt = (8.0 / 14) * (8.0 / 14) * (3.0 / 14), pf = (2.0 / 14) * (2.0 / 14) * (2.0 / 14);
  const Observation o = Obs(Level::kFound, Level::kFound, Level::kLikely);
  EXPECT_NEAR(net.Posterior(o), pt * 0.5 / (pt * 0.5 + pf * 0.5), 1e-12);
  EXPECT_NEAR(net.Posterior(o, 0.2), pt * 0.2 / (pt * 0.2 + pf * 0.8), 1e-12);
  // Evidence against: all Rejected.
  EXPECT_LT(net.Posterior(Obs(Level::kRejected, Level::kRejected, Level::kRejected)), 0.01);
}

TEST(BayesNetTest, JsonRoundTripAndErrorsNameTheField) {
  BayesNet net(0.4, 1.0);
  net.Count(Obs(Level::kFound, Level::kFound, Level::kFound), true);
  const BayesNet back = BayesNet::FromJson(net.ToJson(), "cpt.json");
  EXPECT_EQ(back.counts(), net.counts());
  EXPECT_DOUBLE_EQ(back.prior(), 0.4);
  nlohmann::json bad = net.ToJson();
  bad["sensors"]["shape"]["counts_absent"][2] = -3;
  try {
    BayesNet::FromJson(bad, "cpt.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cpt.json: cpt.sensors.shape: field 'counts_absent[2]' = -3"), std::string::npos)
        << e.what();
  }
  // The likelihoods written for people must be what the counts give; a prior outside (0, 1) and an
  // all-zero row without smoothing are refused, naming the field.
  auto error_of = [](const nlohmann::json& j) {
    try {
      BayesNet::FromJson(j, "m.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  nlohmann::json edited = net.ToJson();
  edited["sensors"]["colour"]["p_given_present"][0] = 1.5;
  EXPECT_NE(error_of(edited).find("m.json: cpt.sensors.colour: field 'p_given_present[0]' = 1.5 is outside [0, 1]"), std::string::npos)
      << error_of(edited);
  edited = net.ToJson();
  edited["sensors"]["colour"]["p_given_present"][0] = 0.5;
  EXPECT_NE(error_of(edited).find("is not what the counts give"), std::string::npos) << error_of(edited);
  edited = net.ToJson();
  edited["prior_present"] = 2;
  EXPECT_NE(error_of(edited).find("m.json: cpt: field 'prior_present' = 2 is outside [0, 1]"), std::string::npos) << error_of(edited);
  nlohmann::json empty = net.ToJson();
  empty["laplace"] = 0;
  empty["sensors"]["colour"]["counts_absent"] = {0, 0, 0, 0};
  for (const char* s : {"colour", "shape", "texture"}) {
    empty["sensors"][s].erase("p_given_present");
    empty["sensors"][s].erase("p_given_absent");
  }
  EXPECT_NE(error_of(empty).find("every count of 'counts_absent' is 0 and laplace is 0"), std::string::npos) << error_of(empty);
  edited = net.ToJson();
  edited["sensors"]["colour"]["extra"] = 1;
  EXPECT_NE(error_of(edited).find("unknown field 'extra'"), std::string::npos) << error_of(edited);
  EXPECT_THROW(BayesNet(1.5), Error);
}

TEST(BayesNetTest, PartialViewsHaveTheirOwnTables) {
  BayesNet net(0.5, 1.0);
  EXPECT_TRUE(net.empty());
  Observation partial_box = Obs(Level::kUnlikely, Level::kRejected, Level::kFound);
  partial_box.partial = true;
  // Without partial views of both classes, a partial view is judged by the full-view tables.
  for (int k = 0; k < 20; ++k) net.Count(Obs(Level::kFound, Level::kFound, Level::kFound), true);
  for (int k = 0; k < 20; ++k) net.Count(Obs(Level::kUnlikely, Level::kRejected, Level::kRejected), false);
  EXPECT_FALSE(net.empty());
  EXPECT_FALSE(net.has_partial());
  Observation as_full = partial_box;
  as_full.partial = false;
  EXPECT_DOUBLE_EQ(net.Posterior(partial_box), net.Posterior(as_full));
  EXPECT_LT(net.Posterior(partial_box), 0.5);  // the full views say: an unlikely colour area and outline is absent
  const double full_before = net.Posterior(as_full);
  // Half-hidden boxes score low on colour area and outline but keep their print; a tin keeps neither.
  for (int k = 0; k < 10; ++k) net.Count(partial_box, true);
  Observation tin = Obs(Level::kUnlikely, Level::kRejected, Level::kRejected);
  tin.partial = true;
  for (int k = 0; k < 10; ++k) net.Count(tin, false);
  EXPECT_TRUE(net.has_partial());
  EXPECT_EQ(net.counts(true)[2][1][3], 10);
  EXPECT_EQ(net.counts()[2][1][3], 20);  // the full-view tables are untouched
  EXPECT_GT(net.Posterior(partial_box), 0.9);  // texture alone: (10 + 1) / (0 + 1) with add-one smoothing
  EXPECT_LT(net.Posterior(tin), 0.1);
  EXPECT_DOUBLE_EQ(net.Posterior(as_full), full_before);
  // Both views' tables survive JSON.
  const BayesNet back = BayesNet::FromJson(net.ToJson(), "cpt.json");
  EXPECT_EQ(back.counts(true), net.counts(true));
  EXPECT_DOUBLE_EQ(back.Posterior(partial_box), net.Posterior(partial_box));
}

TEST(BayesNetTest, AnUnreadSensorIsLeftOutOfTrainingAndJudging) {
  // Texture read nothing (too little of the face showed): the sample counts for colour and shape
  // only, and judging such an observation multiplies colour and shape alone.
  BayesNet net(0.5, 1.0);
  Observation unread = Obs(Level::kFound, Level::kLikely, Level::kRejected);
  unread.read[2] = false;
  for (int k = 0; k < 4; ++k) net.Count(Obs(Level::kFound, Level::kLikely, Level::kFound), true);
  net.Count(unread, true);
  for (int k = 0; k < 5; ++k) net.Count(Obs(Level::kRejected, Level::kLikely, Level::kRejected), false);
  EXPECT_EQ(net.counts()[0][1][3], 5);      // colour counted all five present samples
  EXPECT_EQ(net.counts()[2][1][3], 4);      // texture the four it read
  EXPECT_EQ(net.counts()[2][1][0], 0);      // and not the unread one as Rejected
  const Evidence e = net.Likelihoods(unread);
  const double colour_t = net.Likelihood(Sensor::kColour, Level::kFound, true), colour_f = net.Likelihood(Sensor::kColour, Level::kFound, false);
  const double shape_t = net.Likelihood(Sensor::kShape, Level::kLikely, true), shape_f = net.Likelihood(Sensor::kShape, Level::kLikely, false);
  EXPECT_NEAR(e.given_present, colour_t * shape_t, 1e-12);
  EXPECT_NEAR(e.given_absent, colour_f * shape_f, 1e-12);
  // Read as Rejected, the same scores would speak against the box.
  EXPECT_LT(net.Likelihoods(Obs(Level::kFound, Level::kLikely, Level::kRejected)).Posterior(0.5), e.Posterior(0.5));
  // The document keeps the shorter texture row; a texture row longer than colour's is an error.
  const BayesNet back = BayesNet::FromJson(net.ToJson(), "net.json");
  EXPECT_EQ(back.counts()[2][1][3], 4);
  nlohmann::json bad = net.ToJson();
  bad["sensors"]["texture"]["counts_present"] = {0, 0, 0, 9};
  bad["sensors"]["texture"].erase("p_given_present");
  bad["sensors"]["texture"].erase("p_given_absent");
  EXPECT_THROW(BayesNet::FromJson(bad, "net.json"), Error);
  // Without smoothing, a texture table that read no sample of a class tells nothing.
  BayesNet plain(0.5, 0.0);
  plain.Count(unread, true);
  plain.Count(Obs(Level::kRejected, Level::kRejected, Level::kRejected), false);
  EXPECT_FALSE(plain.Informs(Sensor::kTexture));
  EXPECT_TRUE(plain.Informs(Sensor::kColour));
  const Evidence p = plain.Likelihoods(Obs(Level::kFound, Level::kLikely, Level::kFound));
  EXPECT_DOUBLE_EQ(p.given_present, 1.0 * 1.0);
  EXPECT_NO_THROW(BayesNet::FromJson(plain.ToJson(), "net.json"));
}

TEST(LevelsTest, DiscretizeAtTheThresholds) {
  const LevelThresholds t{0.2, 0.5, 0.8};
  EXPECT_EQ(Discretize(0.1, t), Level::kRejected);
  EXPECT_EQ(Discretize(0.2, t), Level::kUnlikely);
  EXPECT_EQ(Discretize(0.79, t), Level::kLikely);
  EXPECT_EQ(Discretize(0.8, t), Level::kFound);
  EXPECT_EQ(Discretize(NAN, t), Level::kRejected);
  EXPECT_THROW((LevelThresholds{0.5, 0.2, 0.8}.Validate("thresholds.colour")), Error);
}

}  // namespace
}  // namespace seeksim::detector::fusion
