// Every scenario kind's option tables are what docs/scenarios.md shows (a field added, renamed or
// rebounded fails here until the docs say so; the expected table is printed), and their defaults are
// valid.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "scenarios/experiments/detection_scenario.h"
#include "scenarios/experiments/green_box_scenario.h"
#include "scenarios/experiments/interaction_scenario.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios {
namespace {

std::string Docs() {
  std::ifstream in(std::string(SEEKSIM_SOURCE_DIR) + "/docs/scenarios.md");
  std::stringstream docs;
  docs << in.rdbuf();
  return docs.str();
}

template <class Options>
void ExpectDocumented(const options::Schema<Options>& schema, const Options& defaults, const std::string& what) {
  EXPECT_NO_THROW(schema.Validate(defaults, what));
  const std::string table = schema.MarkdownTable(defaults);
  EXPECT_NE(Docs().find(table), std::string::npos) << "docs/scenarios.md should hold " << what << "'s table, verbatim:\n" << table;
}

TEST(OptionTablesTest, TheDocsShowEveryKindsTables) {
  ExpectDocumented(GreenBoxRunSchema(), GreenBoxTrialOptions(), "green_box");
  ExpectDocumented(GreenBoxCameraSchema(), GreenBoxTrialOptions(), "green_box: camera");
  ExpectDocumented(GreenBoxArmSchema(), GreenBoxTrialOptions(), "green_box: arm");
  ExpectDocumented(DetectionScenarioSchema(), DetectionScenario(), "detection");
  ExpectDocumented(InteractionScenarioSchema(), InteractionScenario(), "interaction");
}

// The colour camera's fields of a sensor preset file, at the webcam-class preset's values.
TEST(OptionTablesTest, TheDocsShowTheColourCamerasTable) {
  ExpectDocumented(sim::ColourCameraSchema(), sim::SensorNoiseOptions::StMc33().colour, "the colour camera (st_mc33)");
}

}  // namespace
}  // namespace seeksim::scenarios
