#include "scenarios/datasets/ply_header.h"

#include <charconv>
#include <map>
#include <set>
#include <sstream>

#include "sim/check.h"

namespace seeksim::scenarios {
namespace {

constexpr std::size_t kMaxHeaderBytes = 1 << 16;

int TypeBytes(const std::string& type) {
  static const std::map<std::string, int> kSizes = {{"char", 1},  {"uchar", 1},  {"int8", 1},    {"uint8", 1},   {"short", 2},
                                                    {"ushort", 2}, {"int16", 2},  {"uint16", 2},  {"int", 4},     {"uint", 4},
                                                    {"int32", 4},  {"uint32", 4}, {"float", 4},   {"float32", 4}, {"double", 8},
                                                    {"float64", 8}};
  const auto it = kSizes.find(type);
  return it == kSizes.end() ? 0 : it->second;
}

// The properties a model's elements may have: BOP's models' (and PCL's writer's). PCL's reader asserts
// (aborts the process) on layouts outside them, such as a green and blue without a red, or a colour
// that is not a uchar: it packs red, green and blue (and alpha) into one field as they come.
const std::set<std::string> kVertexProperties = {"x", "y", "z", "nx", "ny", "nz", "red", "green", "blue", "alpha", "curvature",
                                                 "texture_u", "texture_v"};
const std::set<std::string> kFaceLists = {"vertex_indices", "vertex_index", "texcoord"};

}  // namespace

std::int64_t PlyHeader::TriangleBodyBytes() const {
  return vertices * vertex_bytes + faces * (face_count_bytes + 3 * face_index_bytes);
}

PlyHeader CheckPlyFile(const std::string& bytes, const std::string& path) {
  SEEKSIM_THROW_UNLESS(!bytes.empty(), path << ": the PLY file is empty");
  SEEKSIM_THROW_UNLESS(bytes.rfind("ply", 0) == 0 && bytes.size() > 3 && (bytes[3] == '\n' || bytes[3] == '\r'),
                       path << ": not a PLY file (it does not begin with 'ply')");
  PlyHeader h;
  struct Element {
    std::string name;
    std::int64_t count = 0;
    std::int64_t min_bytes = 0;  // binary: scalars and list counts; the smallest an instance can be
    std::set<std::string> names;
    std::vector<std::string> colours;  // red, green, blue, alpha in the order given
    std::string last;                  // the property given last
  };
  std::vector<Element> elements;
  bool ended = false, face_list = false;
  std::size_t at = 0;
  for (int line_number = 1; !ended; ++line_number) {
    const std::size_t stop = bytes.find('\n', at);
    SEEKSIM_THROW_UNLESS(stop != std::string::npos && stop < kMaxHeaderBytes,
                         path << ": the PLY header has no end_header line " << (stop == std::string::npos ? "(the file is cut short)" : "in its first 65536 bytes"));
    std::string line = bytes.substr(at, stop - at);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    at = stop + 1;
    std::istringstream in(line);
    std::vector<std::string> w;
    for (std::string s; in >> s;) w.push_back(s);
    const std::string where = path + ": PLY header line " + std::to_string(line_number);
    if (line_number == 1 || w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "format") {
      SEEKSIM_THROW_UNLESS(w.size() == 3 && (w[1] == "ascii" || w[1] == "binary_little_endian" || w[1] == "binary_big_endian") && w[2] == "1.0",
                           where << ": format must be ascii, binary_little_endian or binary_big_endian 1.0, got '" << line.substr(0, 60) << "'");
      h.format = w[1];
    } else if (w[0] == "element") {
      SEEKSIM_THROW_UNLESS(w.size() == 3, where << ": 'element NAME COUNT', got '" << line.substr(0, 60) << "'");
      Element e;
      e.name = w[1];
      SEEKSIM_THROW_UNLESS(e.name == "vertex" || e.name == "face", where << ": element '" << e.name.substr(0, 32) << "' is not a model's (vertex, face)");
      for (const Element& before : elements) SEEKSIM_THROW_UNLESS(before.name != e.name, where << ": element '" << e.name << "' is given twice");
      const std::int64_t limit = e.name == "vertex" ? kMaxPlyVertices : kMaxPlyFaces;
      const auto [end, error] = std::from_chars(w[2].data(), w[2].data() + w[2].size(), e.count);
      SEEKSIM_THROW_UNLESS(error == std::errc() && end == w[2].data() + w[2].size() && e.count >= 0 && e.count <= limit,
                           where << ": element '" << e.name.substr(0, 32) << "' count " << w[2].substr(0, 32) << " must be a whole number in [0, " << limit << "]");
      if (e.name == "vertex") h.vertices = e.count;
      if (e.name == "face") h.faces = e.count;
      elements.push_back(e);
    } else if (w[0] == "property") {
      SEEKSIM_THROW_UNLESS(!elements.empty(), where << ": a property before any element");
      Element& e = elements.back();
      const std::string& name = w.back();
      SEEKSIM_THROW_UNLESS(e.names.insert(name).second, where << ": property '" << name.substr(0, 32) << "' is given twice");
      if (w.size() == 5 && w[1] == "list") {
        SEEKSIM_THROW_UNLESS(e.name == "face" && kFaceLists.count(name), where << ": list '" << name.substr(0, 32) << "' of element '" << e.name
                                                                                << "' is not one a model has (a face's vertex_indices or texcoord)");
        SEEKSIM_THROW_UNLESS(TypeBytes(w[2]) > 0 && TypeBytes(w[3]) > 0, where << ": list types '" << w[2].substr(0, 16) << "' '" << w[3].substr(0, 16)
                                                                              << "' are not PLY types");
        e.min_bytes += TypeBytes(w[2]);
        if (e.name == "face" && (w[4] == "vertex_indices" || w[4] == "vertex_index")) {
          face_list = true;
          h.face_count_bytes = TypeBytes(w[2]);
          h.face_index_bytes = TypeBytes(w[3]);
        }
      } else {
        SEEKSIM_THROW_UNLESS(w.size() == 3 && TypeBytes(w[1]) > 0, where << ": 'property TYPE NAME' with a PLY type, got '" << line.substr(0, 60) << "'");
        SEEKSIM_THROW_UNLESS(e.name == "vertex" && kVertexProperties.count(name),
                             where << ": property '" << name.substr(0, 32) << "' of element '" << e.name
                                   << "' is not one a model has (a vertex's x, y, z, nx, ny, nz, red, green, blue, alpha, curvature, texture_u, texture_v)");
        const bool position = name == "x" || name == "y" || name == "z";
        SEEKSIM_THROW_UNLESS(!position || w[1] == "float" || w[1] == "float32",
                             where << ": vertex property '" << name << "' must be a float, got '" << w[1].substr(0, 16) << "'");
        const bool colour = name == "red" || name == "green" || name == "blue" || name == "alpha";
        SEEKSIM_THROW_UNLESS(!colour || w[1] == "uchar" || w[1] == "uint8",
                             where << ": colour property '" << name << "' must be a uchar, got '" << w[1].substr(0, 16) << "'");
        const bool previous_colour = !e.colours.empty() && e.last == e.colours.back();
        SEEKSIM_THROW_UNLESS(!colour || e.colours.empty() || previous_colour,
                             where << ": colour property '" << name << "' must follow the other colours directly (red, green, blue, then alpha)");
        if (colour) e.colours.push_back(name);
        e.last = name;
        e.min_bytes += TypeBytes(w[1]);
        if (e.name == "vertex") h.vertex_bytes += TypeBytes(w[1]);
      }
    } else if (w[0] == "end_header") {
      ended = true;
    } else {
      SEEKSIM_THROW(where << ": unknown entry '" << w[0].substr(0, 32) << "'");
    }
  }
  h.body_offset = at;
  SEEKSIM_THROW_UNLESS(!h.format.empty(), path << ": the PLY header has no format line");
  SEEKSIM_THROW_UNLESS(h.vertices > 0, path << ": the PLY holds no vertex");
  for (const Element& e : elements) {
    if (e.name != "vertex") continue;
    SEEKSIM_THROW_UNLESS(e.names.count("x") && e.names.count("y") && e.names.count("z"), path << ": the PLY's vertices lack x, y or z");
    const std::vector<std::string> rgb = {"red", "green", "blue"}, rgba = {"red", "green", "blue", "alpha"};
    SEEKSIM_THROW_UNLESS(e.colours.empty() || e.colours == rgb || e.colours == rgba,
                         path << ": the PLY's vertex colours must be red, green, blue (and alpha) in that order, or none");
  }
  SEEKSIM_THROW_UNLESS(h.faces == 0 || face_list, path << ": the PLY's faces have no vertex_indices list");
  const std::int64_t body = static_cast<std::int64_t>(bytes.size() - h.body_offset);
  std::int64_t instances = 0, smallest = 0;
  for (const Element& e : elements) instances += e.count, smallest += e.count * e.min_bytes;
  if (h.format == "ascii") {
    std::int64_t lines = 0;
    for (std::size_t i = h.body_offset; i < bytes.size(); ++i) lines += bytes[i] == '\n';
    if (bytes.back() != '\n') ++lines;
    SEEKSIM_THROW_UNLESS(lines >= instances, path << ": the header's " << h.vertices << " vertices and " << h.faces << " faces need a line each; the body holds "
                                                  << lines << " (cut short?)");
  } else {
    SEEKSIM_THROW_UNLESS(body >= smallest, path << ": the header's " << h.vertices << " vertices and " << h.faces << " faces need at least " << smallest
                                                << " bytes; the body holds " << body << " (cut short?)");
  }
  return h;
}

}  // namespace seeksim::scenarios
