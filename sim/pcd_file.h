#pragma once
// PCD files read the one way seeksim reads them. The header is checked against the data before
// anything is allocated: every field's size, type and count, WIDTH x HEIGHT = POINTS within the
// limits below, and a data section that holds what the header promises (binary: POINTS x the
// point's bytes; binary_compressed: the sizes of its block; ascii: POINTS rows of numbers, one per
// value). The data is then decoded into a pcl::PCLPointCloud2 here, with PCL's own LZF for the
// compressed kind. PCL's reader (pcl::io::loadPCDFile) is not used for reading: it crashes on a
// 0-byte file, a header cut short, a compressed block whose sizes are 0, data that spells a header
// keyword (it reads on after DATA) and blank or CR lines before the header (all found here or by
// frame_pcd_fuzz). seeksim's clouds are still written by PCL's writer (point_cloud.h).

#include <pcl/PCLPointCloud2.h>

#include <cstdint>
#include <string>
#include <vector>

namespace seeksim::sim {

// A frame is at most 16384 pixels on a side and 2^26 points (8192 x 8192).
inline constexpr std::int64_t kMaxPcdSide = 16384;
inline constexpr std::int64_t kMaxPcdPoints = std::int64_t{1} << 26;

struct PcdField {
  std::string name;
  int size = 0;     // bytes per value: 1, 2, 4 or 8
  char type = 'F';  // I, U or F
  int count = 1;    // values per point
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::int64_t width = 0, height = 0, points = 0;
  std::string data;            // ascii, binary or binary_compressed
  std::size_t data_offset = 0; // where the data section starts in the file
  std::int64_t point_bytes() const;
};

// Parses and checks `bytes`, the whole file at `path` (named in every error): throws seeksim::Error
// naming the line, field and value, or the sizes that disagree.
PcdHeader CheckPcdFile(const std::string& bytes, const std::string& path);
// The points of a file CheckPcdFile accepted, as PCL's reader would give them (fields in the
// header's order, packed, one point after another). Throws naming `path` when the compressed block
// does not unpack to its size or an ascii value does not fit its field's type.
pcl::PCLPointCloud2 DecodePcd(const std::string& bytes, const PcdHeader& header, const std::string& path);

}  // namespace seeksim::sim
