#include "sim/pcd_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <iostream>

#include <cstdint>
#include <cstring>
#include <string>

#include <pcl/io/pcd_io.h>

#include <filesystem>
#include <fstream>
#include <sstream>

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

TEST(PcdFileTest, AWholeFileOfEachKindPasses) {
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

// The decoder gives what PCL's reader gives, field for field and byte for byte, on every kind of file:
// the fuzz seeds (binary, ascii, binary_compressed) and, where ../shared/real is present, the real clouds.
TEST(PcdFileTest, DecodesWhatPclsReaderReads) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(SEEKSIM_SOURCE_DIR) / "tests/fuzz/corpus/frame_pcd_fuzz")) files.push_back(e.path());
  const fs::path real = fs::path(SEEKSIM_SOURCE_DIR) / "../shared/real";
  if (fs::is_directory(real)) {
    for (const auto& e : fs::recursive_directory_iterator(real)) {
      if (e.path().extension() == ".pcd") files.push_back(e.path());
    }
  } else {
    std::cout << "../shared/real is absent: only the seeds are compared\n";
  }
  ASSERT_GE(files.size(), 3u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    std::ifstream in(file, std::ios::binary);
    std::ostringstream os;
    os << in.rdbuf();
    const std::string bytes = os.str();
    const pcl::PCLPointCloud2 mine = DecodePcd(bytes, CheckPcdFile(bytes, file.string()), file.string());
    pcl::PCLPointCloud2 theirs;
    ASSERT_EQ(pcl::io::loadPCDFile(file.string(), theirs), 0);
    EXPECT_EQ(mine.width, theirs.width);
    EXPECT_EQ(mine.height, theirs.height);
    EXPECT_EQ(mine.point_step, theirs.point_step);
    ASSERT_EQ(mine.fields.size(), theirs.fields.size());
    for (size_t k = 0; k < mine.fields.size(); ++k) {
      EXPECT_EQ(mine.fields[k].name, theirs.fields[k].name);
      EXPECT_EQ(mine.fields[k].offset, theirs.fields[k].offset);
      EXPECT_EQ(mine.fields[k].datatype, theirs.fields[k].datatype);
      EXPECT_EQ(mine.fields[k].count, theirs.fields[k].count);
    }
    EXPECT_TRUE(mine.data == theirs.data);
  }
}

TEST(PcdFileTest, EachInconsistencyIsNamed) {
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
  // PCL reads on after DATA: binary data that spells a header keyword would be parsed as one (found by frame_pcd_fuzz).
  EXPECT_THAT(Error(Header("2", "2", "4", "binary") + "COLUMNS" + std::string(41, '\0')),
              HasSubstr("the data after the DATA line begins with 'COLUMNS"));
  EXPECT_THAT(Error(Header("2", "2", "4", "binary") + "\n# x\nWIDTH" + std::string(38, '\0')), HasSubstr("begins with 'WIDTH"));
}

}  // namespace
}  // namespace seeksim::sim
