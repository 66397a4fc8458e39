#include "scenarios/datasets/ply_header.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "tests/support/error_of.h"

namespace seeksim::scenarios {
namespace {

using ::testing::HasSubstr;
using testing::ErrorOf;

std::string Header(const std::string& vertices, const std::string& faces, const std::string& format = "binary_little_endian") {
  return "ply\nformat " + format + " 1.0\ncomment test\nelement vertex " + vertices +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + faces +
         "\nproperty list uchar int vertex_indices\nend_header\n";
}

std::string Error(const std::string& bytes) { return ErrorOf([&] { CheckPlyFile(bytes, "m.ply"); }); }

TEST(PlyHeaderTest, AWholeModelPassesWithItsExactSize) {
  const PlyHeader h = CheckPlyFile(Header("3", "1") + std::string(3 * 12 + 13, '\0'), "m.ply");
  EXPECT_EQ(h.vertices, 3);
  EXPECT_EQ(h.faces, 1);
  EXPECT_EQ(h.TriangleBodyBytes(), 3 * 12 + 13);
  EXPECT_EQ(CheckPlyFile(Header("3", "1", "ascii") + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "m.ply").faces, 1);
}

TEST(PlyHeaderTest, EachInconsistencyIsNamed) {
  EXPECT_THAT(Error(""), HasSubstr("m.ply: the PLY file is empty"));
  EXPECT_THAT(Error("solid cube\n"), HasSubstr("does not begin with 'ply'"));
  EXPECT_THAT(Error(Header("3", "1").substr(0, 50)), HasSubstr("no end_header line (the file is cut short)"));
  EXPECT_THAT(Error(Header("3", "4000000000")), HasSubstr("element 'face' count 4000000000 must be a whole number in [0, 33554432]"));
  EXPECT_THAT(Error(Header("-3", "1")), HasSubstr("element 'vertex' count -3"));
  EXPECT_THAT(Error(Header("3", "1") + std::string(30, '\0')), HasSubstr("need at least 37 bytes; the body holds 30"));
  EXPECT_THAT(Error(Header("3", "1", "ascii") + "0 0 0\n"), HasSubstr("need a line each; the body holds 1"));
  EXPECT_THAT(Error(Header("0", "0")), HasSubstr("holds no vertex"));
  EXPECT_THAT(Error("ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty quad x\nend_header\n"), HasSubstr("with a PLY type"));
}

// PCL's reader aborts on colours that are not uchar or not together (fuzzing found both), and reads
// positions that are not floats as zeros.
std::string Coloured(const std::string& colours) {
  return "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n" + colours + "end_header\n0 0 0 1 2 3\n";
}

TEST(PlyHeaderTest, PositionsAndColoursHaveTheTypesAndOrderPclReads) {
  EXPECT_NO_THROW(CheckPlyFile(Coloured("property uchar red\nproperty uchar green\nproperty uchar blue\n"), "m.ply"));
  EXPECT_NO_THROW(CheckPlyFile(Coloured("property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n"), "m.ply"));
  EXPECT_THAT(Error(Coloured("property short red\nproperty uchar green\nproperty uchar blue\n")),
              HasSubstr("m.ply: PLY header line 7: colour property 'red' must be a uchar, got 'short'"));
  EXPECT_THAT(Error(Coloured("property float red\nproperty uchar green\nproperty uchar blue\n")), HasSubstr("'red' must be a uchar"));
  EXPECT_THAT(Error(Coloured("property uchar red\nproperty float nx\nproperty uchar green\nproperty uchar blue\n")),
              HasSubstr("colour property 'green' must follow the other colours directly"));
  EXPECT_THAT(Error(Coloured("property uchar blue\nproperty uchar green\nproperty uchar red\n")), HasSubstr("red, green, blue (and alpha) in that order"));
  EXPECT_THAT(Error("ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nproperty float y\nproperty float z\nend_header\n0 0 0\n"),
              HasSubstr("PLY header line 4: vertex property 'x' must be a float, got 'double'"));
  EXPECT_THAT(Error(Coloured("property uchar alpha\n")), HasSubstr("in that order, or none"));
  EXPECT_THAT(Error(Coloured("property uchar green\nproperty uchar blue\n")), HasSubstr("in that order, or none"));
}

}  // namespace
}  // namespace seeksim::scenarios
