#include "sim/pcd_header.h"

#include <charconv>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "sim/check.h"

namespace seeksim::sim {
namespace {

// Past this many bytes without a DATA line, the file is not a PCD header.
constexpr std::size_t kMaxHeaderBytes = 1 << 16;
constexpr int kMaxFields = 256, kMaxCount = 4096;

std::vector<std::string> Words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

std::int64_t WholeIn(const std::string& text, std::int64_t lo, std::int64_t hi, const std::string& where) {
  std::int64_t v = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  SEEKSIM_THROW_UNLESS(error == std::errc() && end == text.data() + text.size() && v >= lo && v <= hi,
                       where << " = " << text << " must be a whole number in [" << lo << ", " << hi << "]");
  return v;
}

// A token of an ascii row: a number as strtod reads it whole (nan and inf included).
bool IsNumber(const char* begin, const char* end) {
  if (begin == end || end - begin > 64) return false;
  char buffer[65];
  std::memcpy(buffer, begin, static_cast<std::size_t>(end - begin));
  buffer[end - begin] = '\0';
  char* stop = nullptr;
  std::strtod(buffer, &stop);
  return stop == buffer + (end - begin);
}

void CheckAscii(const std::string& bytes, const PcdHeader& h, const std::string& path) {
  std::int64_t values = 0;
  for (const PcdField& f : h.fields) values += f.count;
  std::int64_t row = 0;
  std::size_t at = h.data_offset;
  while (at < bytes.size()) {
    std::size_t stop = bytes.find('\n', at);
    if (stop == std::string::npos) stop = bytes.size();
    const char* p = bytes.data() + at;
    const char* const end = bytes.data() + stop;
    std::int64_t n = 0;
    bool any = false;
    while (p < end) {
      while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
      if (p == end) break;
      const char* token = p;
      while (p < end && *p != ' ' && *p != '\t' && *p != '\r') ++p;
      any = true;
      SEEKSIM_THROW_UNLESS(IsNumber(token, p), path << ": data row " << row + 1 << ": '" << std::string(token, std::min<std::ptrdiff_t>(p - token, 32))
                                                     << "' is not a number");
      ++n;
    }
    if (any) {
      SEEKSIM_THROW_UNLESS(row < h.points, path << ": the data holds more rows than the header's POINTS " << h.points);
      SEEKSIM_THROW_UNLESS(n == values, path << ": data row " << row + 1 << " has " << n << " values; the header's FIELDS and COUNT need "
                                             << values);
      ++row;
    }
    at = stop + 1;
  }
  SEEKSIM_THROW_UNLESS(row == h.points, path << ": the data holds " << row << " rows; the header's POINTS is " << h.points
                                             << " (the file is cut short?)");
}

}  // namespace

std::int64_t PcdHeader::point_bytes() const {
  std::int64_t n = 0;
  for (const PcdField& f : fields) n += std::int64_t{f.size} * f.count;
  return n;
}

PcdHeader CheckPcdFile(const std::string& bytes, const std::string& path) {
  SEEKSIM_THROW_UNLESS(!bytes.empty(), path << ": the PCD file is empty");
  PcdHeader h;
  std::vector<std::string> names, sizes, types, counts;
  bool has_width = false, has_points = false;
  std::size_t at = 0;
  int line_number = 0;
  while (h.data.empty()) {
    SEEKSIM_THROW_UNLESS(at < bytes.size() && at < kMaxHeaderBytes,
                         path << ": the PCD header ends before its DATA line (" << (at < bytes.size() ? "no DATA line in the first 65536 bytes"
                                                                                                      : "the file is cut short")
                              << ")");
    std::size_t stop = bytes.find('\n', at);
    SEEKSIM_THROW_UNLESS(stop != std::string::npos, path << ": the PCD header ends before its DATA line (the file is cut short)");
    const std::string line = bytes.substr(at, stop - at);
    at = stop + 1;
    ++line_number;
    const std::vector<std::string> words = Words(line);
    if (words.empty() || words[0][0] == '#') continue;
    const std::string& key = words[0];
    const std::string where = path + ": header line " + std::to_string(line_number) + " " + key;
    const std::vector<std::string> values(words.begin() + 1, words.end());
    if (key == "VERSION" || key == "VIEWPOINT") {
    } else if (key == "FIELDS") {
      names = values;
    } else if (key == "SIZE") {
      sizes = values;
    } else if (key == "TYPE") {
      types = values;
    } else if (key == "COUNT") {
      counts = values;
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      SEEKSIM_THROW_UNLESS(values.size() == 1, where << ": give one number, got " << values.size());
      const std::int64_t v = WholeIn(values[0], 0, kMaxPcdPoints, path + ": field '" + key + "'");
      (key == "WIDTH" ? h.width : key == "HEIGHT" ? h.height : h.points) = v;
      has_width = has_width || key == "WIDTH";
      has_points = has_points || key == "POINTS";
    } else if (key == "DATA") {
      SEEKSIM_THROW_UNLESS(values.size() == 1 && (values[0] == "ascii" || values[0] == "binary" || values[0] == "binary_compressed"),
                           where << ": must be ascii, binary or binary_compressed, got '" << line.substr(std::min<std::size_t>(line.size(), 5), 40) << "'");
      h.data = values[0];
      h.data_offset = at;
    } else {
      SEEKSIM_THROW(path << ": header line " << line_number << ": unknown entry '" << key.substr(0, 40) << "' (not a PCD file?)");
    }
  }
  SEEKSIM_THROW_UNLESS(!names.empty() && names.size() <= kMaxFields,
                       path << ": the header's FIELDS must name 1 to " << kMaxFields << " fields, got " << names.size());
  if (counts.empty()) counts.assign(names.size(), "1");
  for (const auto& [list, key] : {std::pair{&sizes, "SIZE"}, std::pair{&types, "TYPE"}, std::pair{&counts, "COUNT"}}) {
    SEEKSIM_THROW_UNLESS(list->size() == names.size(),
                         path << ": the header's " << key << " has " << list->size() << " entries for " << names.size() << " FIELDS");
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    PcdField f;
    f.name = names[i];
    const std::string where = path + ": field '" + f.name + "'";
    f.size = static_cast<int>(WholeIn(sizes[i], 1, 8, where + " SIZE"));
    SEEKSIM_THROW_UNLESS(f.size == 1 || f.size == 2 || f.size == 4 || f.size == 8, where << " SIZE = " << f.size << " must be 1, 2, 4 or 8");
    SEEKSIM_THROW_UNLESS(types[i] == "I" || types[i] == "U" || types[i] == "F", where << " TYPE = '" << types[i].substr(0, 8) << "' must be I, U or F");
    f.type = types[i][0];
    SEEKSIM_THROW_UNLESS(f.type != 'F' || f.size == 4 || f.size == 8, where << ": a float (TYPE F) has SIZE 4 or 8, got " << f.size);
    f.count = static_cast<int>(WholeIn(counts[i], 1, kMaxCount, where + " COUNT"));
    h.fields.push_back(f);
  }
  SEEKSIM_THROW_UNLESS(has_width, path << ": the header has no WIDTH");
  SEEKSIM_THROW_UNLESS(has_points, path << ": the header has no POINTS");
  if (h.height == 0 && h.width > 0) h.height = 1;  // HEIGHT may be left out of an unorganized cloud
  SEEKSIM_THROW_UNLESS(h.width * h.height <= kMaxPcdPoints,
                       path << ": WIDTH x HEIGHT = " << h.width << " x " << h.height << " is over the limit of " << kMaxPcdPoints << " points");
  SEEKSIM_THROW_UNLESS(h.points == h.width * h.height, path << ": field 'POINTS' = " << h.points << " but WIDTH x HEIGHT = " << h.width
                                                           << " x " << h.height << " = " << h.width * h.height);
  const std::int64_t need = h.points * h.point_bytes();
  const std::int64_t have = static_cast<std::int64_t>(bytes.size() - h.data_offset);
  if (h.data == "binary") {
    SEEKSIM_THROW_UNLESS(have >= need, path << ": the header's " << h.points << " points of " << h.point_bytes() << " bytes need " << need
                                            << " bytes of data, the file holds " << have << " (cut short?)");
  } else if (h.data == "binary_compressed") {
    SEEKSIM_THROW_UNLESS(have >= 8, path << ": the compressed data's sizes are missing (the file is cut short)");
    std::uint32_t compressed = 0, uncompressed = 0;
    std::memcpy(&compressed, bytes.data() + h.data_offset, 4);
    std::memcpy(&uncompressed, bytes.data() + h.data_offset + 4, 4);
    SEEKSIM_THROW_UNLESS(uncompressed == need, path << ": the compressed data unpacks to " << uncompressed << " bytes; the header's " << h.points
                                                    << " points of " << h.point_bytes() << " bytes need " << need);
    SEEKSIM_THROW_UNLESS(need == 0 || (compressed > 0 && compressed <= have - 8),
                         path << ": the compressed data claims " << compressed << " bytes, the file holds " << have - 8);
  } else {
    CheckAscii(bytes, h, path);
  }
  return h;
}

}  // namespace seeksim::sim
