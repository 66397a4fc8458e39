#include "sim/json_fields.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/check.h"
#include "tests/support/error_of.h"

namespace seeksim::json {
namespace {

using ::testing::HasSubstr;

using testing::ErrorOf;

TEST(JsonFieldsTest, AKeyGivenTwiceInOneObjectIsRefused) {
  EXPECT_THAT(ErrorOf([] { Parse(R"({"a": 1, "b": {"c": 1, "c": 2}})", "m.json"); }),
              HasSubstr("m.json: field 'c' appears twice in one object"));
  // The same key in two objects is fine.
  EXPECT_NO_THROW(Parse(R"({"a": {"c": 1}, "b": {"c": 2}})", "m.json"));
  EXPECT_THAT(ErrorOf([] { Parse("{not json", "m.json"); }), HasSubstr("m.json: not valid JSON"));
}

TEST(JsonFieldsTest, NumbersAreCheckedForKindFinitenessAndRange) {
  const nlohmann::json j = nlohmann::json::parse(R"({"x": 2, "s": "two", "neg": -1, "big": 1e300, "f": 2.5,
                                                     "seed": 18446744073709551615})");
  EXPECT_THAT(ErrorOf([&] { NumberIn(j, "x", 0, 1, "m.json: cpt"); }), HasSubstr("m.json: cpt: field 'x' = 2 is outside [0, 1]"));
  EXPECT_THAT(ErrorOf([&] { NumberIn(j, "s", 0, 1, "m.json"); }), HasSubstr("field 's' = \"two\" is not a number"));
  EXPECT_THAT(ErrorOf([&] { NumberAbove(j, "neg", 0, 10, "m.json: box"); }), HasSubstr("outside [0, 10]"));
  EXPECT_THAT(ErrorOf([&] { IntegerIn(j, "f", 0, 10, "m.json"); }), HasSubstr("field 'f' = 2.5 is not a whole number"));
  EXPECT_THAT(ErrorOf([&] { IntegerIn(j, "x", 0, 2147483647, "m.json"); }), "no error");
  EXPECT_THAT(ErrorOf([&] { IntegerIn(j, "neg", 0, 2147483647, "m.json"); }), HasSubstr("outside [0, 2147483647]"));
  EXPECT_THAT(ErrorOf([&] { Seed(j, "neg", "m.json"); }), HasSubstr("field 'neg' = -1 must be a whole number in [0, 18446744073709551615]"));
  EXPECT_EQ(Seed(j, "seed", "m.json"), 18446744073709551615ull);
  EXPECT_THAT(ErrorOf([&] { CheckKeys(j, {"x"}, "m.json"); }), HasSubstr("m.json: unknown field 'big' (known: x)"));
  EXPECT_THAT(ErrorOf([&] { Field(j, "missing", "m.json: box"); }), HasSubstr("m.json: box: field 'missing' is missing"));
}

}  // namespace
}  // namespace seeksim::json
