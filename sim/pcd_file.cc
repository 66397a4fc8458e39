#include "sim/pcd_file.h"

#include <pcl/io/lzf.h>

#include <charconv>
#include <cmath>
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

// PCL's reader goes on reading header lines after DATA (skipping blank and '#' lines) until one is not
// a header keyword: binary data that begins with "COLUMNS" or "WIDTH" would be taken for one, and the
// header it then believes allocates what the file does not hold. Such a file is refused here.
void CheckDataIsNotHeader(const std::string& bytes, std::size_t at, const std::string& path) {
  static const char* const kKeywords[] = {"VERSION", "FIELDS", "COLUMNS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  for (int lines = 0; at < bytes.size() && lines < 4096; ++lines) {
    std::size_t stop = bytes.find('\n', at);
    if (stop == std::string::npos) stop = bytes.size();
    const std::vector<std::string> words = Words(bytes.substr(at, std::min<std::size_t>(stop - at, 256)));
    at = stop + 1;
    if (words.empty() || words[0][0] == '#') continue;
    for (const char* k : kKeywords) {
      SEEKSIM_THROW_UNLESS(words[0].compare(0, std::strlen(k), k) != 0,
                           path << ": the data after the DATA line begins with '" << words[0].substr(0, 16)
                                << "', which PCL's reader would take for a header line");
    }
    return;
  }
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
  CheckDataIsNotHeader(bytes, h.data_offset, path);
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

namespace seeksim::sim {
namespace {

std::uint8_t Datatype(const PcdField& f, const std::string& path) {
  using F = pcl::PCLPointField;
  if (f.type == 'F') return f.size == 4 ? F::FLOAT32 : F::FLOAT64;
  const bool is_signed = f.type == 'I';
  switch (f.size) {
    case 1: return is_signed ? F::INT8 : F::UINT8;
    case 2: return is_signed ? F::INT16 : F::UINT16;
    case 4: return is_signed ? F::INT32 : F::UINT32;
    case 8: return is_signed ? F::INT64 : F::UINT64;
  }
  SEEKSIM_THROW(path << ": field '" << f.name << "' has no PCL type");
}

// One ascii value into its field's bytes; integers must be whole and within their type.
void Store(double v, const PcdField& f, std::uint8_t* out, const std::string& path, std::int64_t row) {
  auto whole = [&](double lo, double hi) {
    SEEKSIM_THROW_UNLESS(std::isfinite(v) && v == std::floor(v) && v >= lo && v <= hi,
                         path << ": data row " << row + 1 << ": field '" << f.name << "' = " << ExactNumber(v) << " does not fit its type "
                              << f.type << f.size);
  };
  if (f.type == 'F') {
    if (f.size == 4) {
      const float x = static_cast<float>(v);
      std::memcpy(out, &x, 4);
    } else {
      std::memcpy(out, &v, 8);
    }
    return;
  }
  const double bits = 8.0 * f.size;
  if (f.type == 'I') {
    whole(-std::pow(2.0, bits - 1), std::pow(2.0, bits - 1) - 1);
    const std::int64_t x = static_cast<std::int64_t>(v);
    std::memcpy(out, &x, static_cast<std::size_t>(f.size));  // little-endian: the low bytes
  } else {
    whole(0, std::pow(2.0, bits) - 1);
    const std::uint64_t x = static_cast<std::uint64_t>(v);
    std::memcpy(out, &x, static_cast<std::size_t>(f.size));
  }
}

}  // namespace

pcl::PCLPointCloud2 DecodePcd(const std::string& bytes, const PcdHeader& h, const std::string& path) {
  pcl::PCLPointCloud2 cloud;
  cloud.width = static_cast<std::uint32_t>(h.width);
  cloud.height = static_cast<std::uint32_t>(h.height);
  cloud.point_step = static_cast<std::uint32_t>(h.point_bytes());
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.is_dense = false;
  std::vector<std::uint32_t> offsets;
  std::uint32_t offset = 0;
  for (const PcdField& f : h.fields) {
    pcl::PCLPointField p;
    p.name = f.name;
    p.offset = offset;
    p.datatype = Datatype(f, path);
    p.count = static_cast<std::uint32_t>(f.count);
    cloud.fields.push_back(p);
    offsets.push_back(offset);
    offset += static_cast<std::uint32_t>(f.size * f.count);
  }
  const std::size_t n = static_cast<std::size_t>(h.points), step = cloud.point_step;
  cloud.data.resize(n * step);
  if (h.data == "binary") {
    if (!cloud.data.empty()) std::memcpy(cloud.data.data(), bytes.data() + h.data_offset, cloud.data.size());
  } else if (h.data == "binary_compressed") {
    std::uint32_t compressed = 0, uncompressed = 0;
    std::memcpy(&compressed, bytes.data() + h.data_offset, 4);
    std::memcpy(&uncompressed, bytes.data() + h.data_offset + 4, 4);
    if (n > 0) {
      // Stored field by field (all x, then all y, ...); unpacked, then interleaved point by point.
      std::vector<std::uint8_t> fields(uncompressed);
      const unsigned got = pcl::lzfDecompress(bytes.data() + h.data_offset + 8, compressed, fields.data(), uncompressed);
      SEEKSIM_THROW_UNLESS(got == uncompressed, path << ": the compressed data is damaged (it unpacks to " << got << " of its " << uncompressed << " bytes)");
      std::size_t block = 0;
      for (std::size_t k = 0; k < h.fields.size(); ++k) {
        const std::size_t width = static_cast<std::size_t>(h.fields[k].size) * h.fields[k].count;
        for (std::size_t i = 0; i < n; ++i) std::memcpy(cloud.data.data() + i * step + offsets[k], fields.data() + block + i * width, width);
        block += n * width;
      }
    }
  } else {  // ascii: CheckPcdFile found POINTS rows of numbers, one per value
    std::size_t at = h.data_offset;
    std::int64_t row = 0;
    while (at < bytes.size() && row < h.points) {
      std::size_t stop = bytes.find('\n', at);
      if (stop == std::string::npos) stop = bytes.size();
      const char* p = bytes.data() + at;
      const char* const end = bytes.data() + stop;
      at = stop + 1;
      std::vector<double> values;
      while (p < end) {
        while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
        if (p == end) break;
        const char* token = p;
        while (p < end && *p != ' ' && *p != '\t' && *p != '\r') ++p;
        values.push_back(std::strtod(std::string(token, p).c_str(), nullptr));
      }
      if (values.empty()) continue;
      std::size_t v = 0;
      for (std::size_t k = 0; k < h.fields.size(); ++k) {
        for (int c = 0; c < h.fields[k].count; ++c, ++v) {
          Store(values[v], h.fields[k], cloud.data.data() + static_cast<std::size_t>(row) * step + offsets[k] + c * h.fields[k].size, path, row);
        }
      }
      ++row;
    }
  }
  return cloud;
}

}  // namespace seeksim::sim
