#pragma once
// A PCD file's header, checked against its data before any reader allocates or touches a point:
// every field's size, type and count, WIDTH x HEIGHT = POINTS within the limits below, and a data
// section that holds exactly what the header promises (binary: POINTS x the point's bytes;
// binary_compressed: the sizes of its block; ascii: POINTS rows of numbers, one per value).
// PCL's reader (pcl::io::loadPCDFile) is then given only files that passed; on its own it crashes
// on a 0-byte file, a header cut short or a compressed block whose sizes are 0.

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

}  // namespace seeksim::sim
