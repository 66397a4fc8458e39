// The options table: a setting read from a file and from a command line goes through the same
// checks, a tuning grid's number through the same bounds, and Validate holds a whole struct to them.

#include "sim/option_schema.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/check.h"
#include "tests/support/error_of.h"

namespace seeksim::options {
namespace {

using ::testing::HasSubstr;
using testing::ErrorOf;

struct Toy {
  int depth = 3;
  double prob = 0.9;
  bool strict = true;
  enum class Rule { kPaper, kFixed } rule = Rule::kPaper;
  int rows = 2, cols = 3;
};

const Schema<Toy>& ToySchema() {
  static const Schema<Toy> schema({
      IntegerField<Toy>(Info("depth", "--depth", "levels").Tunable({"DEPTH", "depth"}).In({1, 6}), &Toy::depth),
      NumberField<Toy>(Info("prob", "--prob", "a probability").In({0, 1, true, false}), &Toy::prob),
      BooleanField<Toy>(Info("strict", "--strict", "no slack"), &Toy::strict),
      ChoiceField<Toy>(Info("rule", "--rule", "which prior").OneOf({"paper", "fixed"}), &Toy::rule),
      GridField<Toy>(Info("split", "--split", "rows x cols").Tunable({"rows", "cols"}).In({1, 8}), &Toy::rows, &Toy::cols),
  });
  return schema;
}

TEST(OptionSchemaTest, AFileAndACommandLineSetTheSameValues) {
  Toy from_file, from_flags;
  ToySchema().Read(YAML::Load("{depth: 5, prob: 0.5, strict: false, rule: fixed, split: [4, 1]}"), from_file, "toy.yaml: toy");
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"depth", "5"}, {"prob", "0.5"}, {"strict", "false"}, {"rule", "fixed"}, {"split", "4x1"}}) {
    ToySchema().Set(from_flags, name, text, "--" + name);
  }
  for (const Toy& t : {from_file, from_flags}) {
    EXPECT_EQ(t.depth, 5);
    EXPECT_EQ(t.prob, 0.5);
    EXPECT_FALSE(t.strict);
    EXPECT_EQ(t.rule, Toy::Rule::kFixed);
    EXPECT_EQ(t.rows, 4);
    EXPECT_EQ(t.cols, 1);
  }
}

TEST(OptionSchemaTest, AbsentKeysKeepTheirValues) {
  Toy t;
  t.depth = 4;
  ToySchema().Read(YAML::Load("{prob: 0.25}"), t, "toy");
  EXPECT_EQ(t.depth, 4);
  EXPECT_EQ(t.prob, 0.25);
}

TEST(OptionSchemaTest, BadValuesNameTheFileFieldOrFlagAndTheBound) {
  Toy t;
  const Schema<Toy>& s = ToySchema();
  EXPECT_THAT(ErrorOf([&] { s.Read(YAML::Load("{depth: 7}"), t, "toy.yaml: toy"); }),
              HasSubstr("toy.yaml: toy: field 'depth' = 7 is outside [1, 6]"));
  EXPECT_THAT(ErrorOf([&] { s.Set(t, "depth", "7", "--depth"); }), HasSubstr("--depth = 7 is outside [1, 6]"));
  EXPECT_THAT(ErrorOf([&] { s.Set(t, "depth", "2.5", "--depth"); }), HasSubstr("--depth = 2.5 is not a whole number"));
  EXPECT_THAT(ErrorOf([&] { s.Set(t, "prob", "0", "--prob"); }), HasSubstr("--prob = 0 is outside (0, 1]"));
  EXPECT_THAT(ErrorOf([&] { s.Set(t, "prob", "nan", "--prob"); }), HasSubstr("--prob"));
  EXPECT_THAT(ErrorOf([&] { s.Set(t, "prob", "1e999", "--prob"); }), HasSubstr("--prob"));
  EXPECT_THAT(ErrorOf([&] { s.Set(t, "strict", "maybe", "--strict"); }), HasSubstr("--strict = 'maybe' must be true or false"));
  EXPECT_THAT(ErrorOf([&] { s.Set(t, "rule", "flat", "--rule"); }), HasSubstr("--rule = 'flat' must be paper or fixed"));
  EXPECT_THAT(ErrorOf([&] { s.Set(t, "split", "2by3", "--split"); }), HasSubstr("--split = '2by3' must be ROWSxCOLS"));
  EXPECT_THAT(ErrorOf([&] { s.Set(t, "split", "x3", "--split"); }), HasSubstr("must be ROWSxCOLS"));
  EXPECT_THAT(ErrorOf([&] { s.Set(t, "split", "2x9", "--split"); }), HasSubstr("--split cols = 9 is outside [1, 8]"));
  EXPECT_THAT(ErrorOf([&] { s.Read(YAML::Load("{split: [2]}"), t, "toy"); }), HasSubstr("field 'split' must be [rows, cols]"));
  EXPECT_THAT(ErrorOf([&] { s.Read(YAML::Load("{split: [two, 3]}"), t, "toy"); }),
              HasSubstr("field 'split' rows = 'two' is not a number"));
  EXPECT_THAT(ErrorOf([&] { s.Read(YAML::Load("{depht: 3}"), t, "toy"); }), HasSubstr("toy: unknown field 'depht' (known: depth, prob"));
  EXPECT_THAT(ErrorOf([&] { s.Read(YAML::Load("{depth: 3, depth: 4}"), t, "toy"); }), HasSubstr("'depth' appears twice"));
  EXPECT_THAT(ErrorOf([&] { s.Read(YAML::Load("[1, 2]"), t, "toy"); }), HasSubstr("toy: must be a map"));
  EXPECT_THAT(ErrorOf([&] { s.Read(YAML::Load("{depth: [1]}"), t, "toy"); }), HasSubstr("field 'depth' = a list is not a number"));
  EXPECT_THAT(ErrorOf([&] { s.Set(t, "depth", "", "--depth"); }), HasSubstr("--depth is empty"));
  // Nothing is half set by a refused value.
  EXPECT_EQ(t.depth, 3);
  EXPECT_EQ(t.rows, 2);
}

TEST(OptionSchemaTest, ExtraKeysAreLeftToTheCaller) {
  Toy t;
  ToySchema().Read(YAML::Load("{depth: 2, order: true}"), t, "toy", {"order"});
  EXPECT_EQ(t.depth, 2);
}

TEST(OptionSchemaTest, ATuningGridSetsEachNameWithinTheBounds) {
  Toy t;
  const Schema<Toy>& s = ToySchema();
  s.Tune(t, "DEPTH", 2);
  EXPECT_EQ(t.depth, 2);
  s.Tune(t, "cols", 5);
  EXPECT_EQ(t.rows, 2);
  EXPECT_EQ(t.cols, 5);
  EXPECT_EQ(s.TuneField("DEPTH"), "depth");
  EXPECT_EQ(s.TuneField("rows"), "rows");
  EXPECT_EQ(s.TuneField("prob"), "");
  EXPECT_EQ(s.TuneNames(), (std::vector<std::string>{"DEPTH", "depth", "rows", "cols"}));
  EXPECT_THAT(ErrorOf([&] { s.Tune(t, "depth", 1.5); }), HasSubstr("--param depth = 1.5 is not a whole number"));
  EXPECT_THAT(ErrorOf([&] { s.Tune(t, "rows", 0); }), HasSubstr("--param rows = 0 is outside [1, 8]"));
  EXPECT_THAT(ErrorOf([&] { s.Tune(t, "prob", 0.5); }), HasSubstr("--param prob: not a tunable parameter (DEPTH, depth, rows, cols)"));
  EXPECT_EQ(t.depth, 2);
}

TEST(OptionSchemaTest, ValidateHoldsEveryFieldToItsBounds) {
  Toy t;
  EXPECT_NO_THROW(ToySchema().Validate(t, "toy"));
  t.cols = 0;
  EXPECT_THAT(ErrorOf([&] { ToySchema().Validate(t, "toy"); }), HasSubstr("toy.split cols = 0 is outside [1, 8]"));
  t = Toy{};
  t.rule = static_cast<Toy::Rule>(5);
  EXPECT_THAT(ErrorOf([&] { ToySchema().Validate(t, "toy"); }), HasSubstr("toy.rule = 5 must be paper or fixed"));
}

TEST(OptionSchemaTest, TheDocsTableListsEveryFieldWithItsDefault) {
  const std::string table = ToySchema().MarkdownTable(Toy{});
  EXPECT_THAT(table, HasSubstr("| `depth` | `--depth` | `DEPTH`, `depth` | whole, [1, 6] | `3` | levels |"));
  EXPECT_THAT(table, HasSubstr("| `rule` | `--rule` |  | paper \\| fixed | `paper` | which prior |"));
  EXPECT_THAT(table, HasSubstr("| `split` | `--split` | `rows`, `cols` | each whole in [1, 8] | `[2, 3]` | rows x cols |"));
}

}  // namespace
}  // namespace seeksim::options
