// Seed 001's Tables 1-3 beside the paper's (training_tables.h): a network counted by hand, its rows
// normalized, the paper's rows and the difference per cell, as text and as JSON.

#include "scenarios/training/training_tables.h"

#include <gtest/gtest.h>

namespace seeksim::scenarios {
namespace {

namespace fusion = detector::fusion;

fusion::Observation Levels(int colour, int shape, int texture) {
  fusion::Observation o;
  o.levels = {static_cast<fusion::Level>(colour), static_cast<fusion::Level>(shape), static_cast<fusion::Level>(texture)};
  return o;
}

TEST(TrainingTablesTest, EachCptIsSetBesideThePapersRowWithTheDifference) {
  fusion::BayesNet cpt(0.5, 0.0);
  // The box there: 3 samples Found on every sensor, 1 Likely; not there: 4 Rejected.
  for (int i = 0; i < 3; ++i) cpt.Count(Levels(3, 3, 3), true);
  cpt.Count(Levels(2, 2, 2), true);
  for (int i = 0; i < 4; ++i) cpt.Count(Levels(0, 0, 0), false);
  const auto tables = CompareWithPaper(cpt);
  // Table 1 (colour): ours T = (0, 0, 0.25, 0.75); the paper's T = (12, 21, 74, 2893) / 3000.
  EXPECT_DOUBLE_EQ(tables[0].normalized[0][3], 0.75);
  EXPECT_DOUBLE_EQ(tables[0].normalized[1][0], 1.0);
  EXPECT_NEAR(tables[0].paper[0][3], 2893.0 / 3000, 1e-12);
  EXPECT_NEAR(tables[2].paper[1][0], 2929.0 / 3000, 1e-12);  // Table 3, F, T_Rejected
  EXPECT_NEAR(tables[1].difference[0][3], 0.75 - 2917.0 / 3000, 1e-12);
  EXPECT_DOUBLE_EQ(tables[1].counts[0][2], 1);

  const nlohmann::json j = CptBesidePaperJson(cpt);
  for (const char* key : {"cpt_colour", "cpt_shape", "cpt_texture"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    for (const char* row : {"T", "F"}) {
      ASSERT_EQ(j[key][row].size(), 4u);
      ASSERT_EQ(j[key]["paper"][row].size(), 4u);
      ASSERT_EQ(j[key]["difference"][row].size(), 4u);
    }
  }
  EXPECT_DOUBLE_EQ(j["cpt_texture"]["T"][3].get<double>(), 0.75);
  EXPECT_NEAR(j["cpt_colour"]["paper"]["F"][0].get<double>(), 2886.0 / 3000, 1e-12);

  const std::string text = FormatCptTables(cpt);
  EXPECT_NE(text.find("0.250 0.750 | 0.004 0.007 0.025 0.964 | -0.004 -0.007 +0.225 -0.214"), std::string::npos) << text;
}

TEST(TrainingTablesTest, AnEmptyRowIsZerosNotADivisionByZero) {
  const fusion::BayesNet cpt(0.5, 0.0);
  const auto tables = CompareWithPaper(cpt);
  for (const auto& t : tables) {
    for (double x : t.normalized[0]) EXPECT_EQ(x, 0.0);
  }
}

}  // namespace
}  // namespace seeksim::scenarios
