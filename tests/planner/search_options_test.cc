// The search's settings: their defaults are valid, their one table is what the docs show, and
// Validate holds every field to the table's bounds.

#include "planner/search_options.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "sim/check.h"
#include "tests/support/error_of.h"

namespace seeksim::planner {
namespace {

using ::testing::HasSubstr;
using testing::ErrorOf;

TEST(SearchOptionsTest, TheDefaultsAreValid) { EXPECT_NO_THROW(SearchOptions().Validate()); }

TEST(SearchOptionsTest, ValidateNamesTheFieldAndItsBound) {
  SearchOptions o;
  o.max_depth = 7;
  EXPECT_THAT(ErrorOf([&] { o.Validate(); }), HasSubstr("search.max_depth = 7 is outside [1, 6]"));
  o = SearchOptions();
  o.min_prob = 0.95;
  EXPECT_THAT(ErrorOf([&] { o.Validate(); }), HasSubstr("MinProbValue = 0.95 must be below MaxProbValue = 0.9"));
  o = SearchOptions();
  o.margin = 1;
  EXPECT_THAT(ErrorOf([&] { o.Validate(); }), HasSubstr("search.margin = 1 is outside [0, 1)"));
  o = SearchOptions();
  o.workspace.side = 0;
  EXPECT_THAT(ErrorOf([&] { o.Validate(); }), HasSubstr("workspace side"));
}

TEST(SearchOptionsTest, ThePapersNamesAndOursAreOneParameter) {
  const auto& s = SearchOptionsSchema();
  EXPECT_EQ(s.TuneField("MAXDEPTH"), "max_depth");
  EXPECT_EQ(s.TuneField("max_depth"), "max_depth");
  EXPECT_EQ(s.TuneField("MaxProbValue"), "max_prob");
  EXPECT_EQ(s.TuneField("MinProbValue"), "min_prob");
  SearchOptions o;
  s.Tune(o, "initial_cols", 4);
  EXPECT_EQ(o.initial_rows, 2);
  EXPECT_EQ(o.initial_cols, 4);
}

TEST(SearchOptionsTest, EveryFieldHasAFlagAndADocLine) {
  for (const auto& f : SearchOptionsSchema().fields()) {
    std::string flag = "--" + f.info.name;
    for (char& c : flag) c = c == '_' ? '-' : c;
    EXPECT_EQ(f.info.flag, flag) << f.info.name;
    EXPECT_FALSE(f.info.doc.empty()) << f.info.name;
  }
  EXPECT_STREQ(RegionPriorName(SearchOptions::RegionPrior::kFixed), "fixed");
  EXPECT_STREQ(RejectName(SearchOptions::Reject::kSearch), "search");
}

// docs/scenarios.md shows the table the code reads: a field added, renamed or rebounded in the
// schema fails here until the docs say so (the expected table is printed).
TEST(SearchOptionsTest, TheDocsShowTheSchemasTable) {
  std::ifstream in(std::string(SEEKSIM_SOURCE_DIR) + "/docs/scenarios.md");
  ASSERT_TRUE(in) << "docs/scenarios.md is missing";
  std::stringstream docs;
  docs << in.rdbuf();
  const std::string table = SearchOptionsSchema().MarkdownTable(SearchOptions());
  EXPECT_NE(docs.str().find(table), std::string::npos) << "docs/scenarios.md should hold, verbatim:\n" << table;
}

}  // namespace
}  // namespace seeksim::planner
