#include "sim/yaml_fields.h"

#include <gtest/gtest.h>

#include <fstream>

#include "sim/check.h"
#include "tests/support/error_of.h"

namespace seeksim::yaml {
namespace {

using testing::ErrorOf;

TEST(YamlFieldsTest, ReadersCheckTypeRangeAndPresence) {
  const YAML::Node m = YAML::Load("{a: 2.5, n: 3, s: mug, v: [1, 2, 3], r: [0.1, 0.2], l: [x, y]}");
  EXPECT_DOUBLE_EQ(Number(m, "a", "f"), 2.5);
  EXPECT_DOUBLE_EQ(NumberOr(m, "missing", 7, 0, 10, "f"), 7);
  EXPECT_EQ(IntegerIn(m, "n", 0, 5, "f"), 3);
  EXPECT_EQ(String(m, "s", "f"), "mug");
  EXPECT_EQ(Vector3(m, "v", "f"), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(Range(m, "r", "f").second, 0.2);
  EXPECT_EQ(Strings(m, "l", "f").size(), 2u);
  EXPECT_TRUE(Strings(m, "none", "f").empty());
  EXPECT_NE(ErrorOf([&] { NumberIn(m, "a", 0, 1, "x.yaml: a map"); }).find("x.yaml: a map: field 'a' = 2.5 is outside [0, 1]"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { Number(m, "s", "f"); }).find("field 's' = 'mug' is not a number"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { Number(m, "b", "f"); }).find("field 'b' is missing"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { IntegerIn(m, "a", 0, 5, "f"); }).find("not a whole number"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { Vector3(m, "r", "f"); }).find("must be [x, y, z]"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { Range(YAML::Load("{r: [2, 1]}"), "r", "f"); }).find("min <= max"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { CheckKeys(m, {"a", "n"}, "f"); }).find("unknown field"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { Number(YAML::Load("[1, 2]"), "a", "f"); }).find("must be a map"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { Number(YAML::Load("{a: .inf}"), "a", "f"); }).find("not finite"), std::string::npos);
}

TEST(YamlFieldsTest, FilesThatAreMissingOrMalformedAreNamedWithTheLine) {
  EXPECT_NE(ErrorOf([] { LoadFile("/nonexistent/x.yaml"); }).find("'/nonexistent/x.yaml': no such file"), std::string::npos);
  const std::string path = ::testing::TempDir() + "/bad_fields.yaml";
  std::ofstream(path) << "a: 1\nb: [1, 2\n";
  const std::string e = ErrorOf([&] { LoadFile(path); });
  EXPECT_NE(e.find(path + ": not valid YAML (line"), std::string::npos) << e;
}

}  // namespace
}  // namespace seeksim::yaml
