#include "sim/pcd_header.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "tests/support/error_of.h"

namespace seeksim::sim {
namespace {

using ::testing::HasSubstr;
using testing::ErrorOf;

std::string Header(const std::string& width, const std::string& height, const std::string& points, const std::string& data) {
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " + width + "\nHEIGHT " + height +
         "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + points + "\nDATA " + data + "\n";
}

std::string Error(const std::string& bytes) { return ErrorOf([&] { CheckPcdFile(bytes, "f.pcd"); }); }

TEST(PcdHeaderTest, AWholeFileOfEachKindPasses) {
  const PcdHeader binary = CheckPcdFile(Header("2", "2", "4", "binary") + std::string(48, '\0'), "f.pcd");
  EXPECT_EQ(binary.width, 2);
  EXPECT_EQ(binary.point_bytes(), 12);
  EXPECT_EQ(CheckPcdFile(Header("2", "1", "2", "ascii") + "1 2 3\nnan nan nan\n", "f.pcd").points, 2);
  std::string sizes(8, '\0');
  const std::uint32_t compressed = 5, uncompressed = 48;
  std::memcpy(sizes.data(), &compressed, 4);
  std::memcpy(sizes.data() + 4, &uncompressed, 4);
  EXPECT_EQ(CheckPcdFile(Header("2", "2", "4", "binary_compressed") + sizes + "12345", "f.pcd").data, "binary_compressed");
}

TEST(PcdHeaderTest, EachInconsistencyIsNamed) {
  EXPECT_THAT(Error(""), HasSubstr("f.pcd: the PCD file is empty"));
  EXPECT_THAT(Error("hello\n"), HasSubstr("unknown entry 'hello'"));
  EXPECT_THAT(Error(Header("2", "2", "4", "binary").substr(0, 40)), HasSubstr("ends before its DATA line"));
  EXPECT_THAT(Error(Header("-64", "2", "4", "binary")), HasSubstr("field 'WIDTH' = -64 must be a whole number in [0, 67108864]"));
  EXPECT_THAT(Error(Header("200000", "200000", "40000000000", "binary")), HasSubstr("field 'POINTS' = 40000000000"));
  EXPECT_THAT(Error(Header("4", "4", "17", "binary")), HasSubstr("field 'POINTS' = 17 but WIDTH x HEIGHT = 4 x 4 = 16"));
  EXPECT_THAT(Error(Header("2", "2", "4", "binary") + std::string(47, '\0')), HasSubstr("need 48 bytes of data, the file holds 47"));
  EXPECT_THAT(Error(Header("2", "2", "4", "binary_compressed") + std::string(8, '\0')), HasSubstr("unpacks to 0 bytes"));
  EXPECT_THAT(Error(Header("2", "1", "2", "ascii") + "a b c\n1 2 3\n"), HasSubstr("data row 1: 'a' is not a number"));
  EXPECT_THAT(Error(Header("2", "1", "2", "ascii") + "1 2\n1 2 3\n"), HasSubstr("data row 1 has 2 values; the header's FIELDS and COUNT need 3"));
  EXPECT_THAT(Error(Header("2", "1", "2", "ascii") + "1 2 3\n"), HasSubstr("the data holds 1 rows; the header's POINTS is 2"));
  EXPECT_THAT(Error("FIELDS x y\nSIZE 4\nTYPE F F\nWIDTH 1\nPOINTS 1\nDATA binary\n"), HasSubstr("SIZE has 1 entries for 2 FIELDS"));
  EXPECT_THAT(Error("FIELDS x\nSIZE 3\nTYPE F\nWIDTH 1\nPOINTS 1\nDATA binary\n"), HasSubstr("SIZE = 3 must be 1, 2, 4 or 8"));
  EXPECT_THAT(Error("FIELDS x\nSIZE 4\nTYPE F\nWIDTH 1\nPOINTS 1\nDATA zip\n"), HasSubstr("must be ascii, binary or binary_compressed"));
}

}  // namespace
}  // namespace seeksim::sim
