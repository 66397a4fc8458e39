#pragma once
// A PLY file's header, checked against the file before PCL's reader allocates anything: the format,
// each element's count within the limits below, each property a type PLY names, and a body that can
// hold what the header promises (binary: at least the bytes of its vertices and of its faces at their
// smallest; ascii: at least a line per vertex and face). On its own PCL's reader answers a PLY that
// claims 4*10^9 faces with std::bad_alloc and an empty one with lines on stderr.

#include <cstdint>
#include <string>
#include <vector>

namespace seeksim::scenarios {

// A model of at most 2^24 vertices and 2^25 faces (BOP's largest are below 10^6).
inline constexpr std::int64_t kMaxPlyVertices = std::int64_t{1} << 24, kMaxPlyFaces = std::int64_t{1} << 25;

struct PlyHeader {
  std::string format;  // ascii, binary_little_endian or binary_big_endian
  std::int64_t vertices = 0, faces = 0;
  std::size_t body_offset = 0;
  // The body's exact size in bytes when every element's size is known (binary, faces all triangles);
  // how a writer checks that the file it wrote is whole.
  std::int64_t TriangleBodyBytes() const;
  int vertex_bytes = 0;                 // binary: one vertex's bytes (no list properties)
  int face_count_bytes = 0, face_index_bytes = 0;  // binary: the face list's count and index sizes
};

// Throws seeksim::Error naming `path`, the line and the value unless `bytes` is such a PLY.
PlyHeader CheckPlyFile(const std::string& bytes, const std::string& path);

}  // namespace seeksim::scenarios
