#include "sim/image_file.h"

#include <zlib.h>

#include <cstring>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "sim/check.h"
#include "sim/files.h"

namespace seeksim::sim {
namespace {

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

std::uint32_t BigEndian(const std::string& bytes, std::size_t at) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + at);
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

// Bits per pixel of a PNG colour type at a bit depth; 0 when PNG does not allow the pair.
int BitsPerPixel(int colour_type, int depth) {
  const auto allowed = [&](std::initializer_list<int> depths) {
    for (int d : depths) {
      if (d == depth) return true;
    }
    return false;
  };
  switch (colour_type) {
    case 0: return allowed({1, 2, 4, 8, 16}) ? depth : 0;      // grey
    case 2: return allowed({8, 16}) ? 3 * depth : 0;           // RGB
    case 3: return allowed({1, 2, 4, 8}) ? depth : 0;          // palette
    case 4: return allowed({8, 16}) ? 2 * depth : 0;           // grey + alpha
    case 6: return allowed({8, 16}) ? 4 * depth : 0;           // RGBA
    default: return 0;
  }
}

// The inflated size of the IDAT stream, or -1 where it is not a whole zlib stream; stops past `limit`.
std::int64_t InflatedSize(const std::string& idat, std::int64_t limit) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return -1;
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(idat.data()));
  z.avail_in = static_cast<uInt>(idat.size());
  unsigned char out[1 << 15];
  std::int64_t total = 0;
  int rc = Z_OK;
  while (rc == Z_OK && total <= limit) {
    z.next_out = out;
    z.avail_out = sizeof out;
    rc = inflate(&z, Z_NO_FLUSH);
    total += static_cast<std::int64_t>(sizeof out - z.avail_out);
    if (rc == Z_BUF_ERROR && z.avail_in == 0) break;  // the stream ends early
  }
  inflateEnd(&z);
  return rc == Z_STREAM_END ? total : -1;
}

}  // namespace

cv::Size CheckPngBytes(const std::string& bytes, const std::string& path) {
  SEEKSIM_THROW_UNLESS(bytes.size() >= 8 && std::memcmp(bytes.data(), kPngSignature, 8) == 0, path << ": not a PNG file (no PNG signature)");
  std::size_t at = 8;
  std::int64_t width = 0, height = 0, expected = -1;
  bool interlaced = false, ended = false;
  std::string idat;
  for (int chunk = 0; !ended; ++chunk) {
    SEEKSIM_THROW_UNLESS(at + 12 <= bytes.size(), path << ": the PNG is cut short after " << at << " bytes (no IEND chunk)");
    const std::uint32_t length = BigEndian(bytes, at);
    const std::string type = bytes.substr(at + 4, 4);
    SEEKSIM_THROW_UNLESS(length <= bytes.size() - at - 12, path << ": the PNG's chunk '" << (std::isprint(static_cast<unsigned char>(type[0])) ? type : "?")
                                                                << "' claims " << length << " bytes past the file's end (cut short?)");
    const std::uint32_t crc = static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(bytes.data() + at + 4), length + 4));
    SEEKSIM_THROW_UNLESS(crc == BigEndian(bytes, at + 8 + length), path << ": the PNG's chunk " << chunk << " ('" << type << "') fails its CRC (the file is damaged)");
    const std::size_t data = at + 8;
    if (chunk == 0) {
      SEEKSIM_THROW_UNLESS(type == "IHDR" && length == 13, path << ": the PNG does not begin with its IHDR chunk");
      width = BigEndian(bytes, data);
      height = BigEndian(bytes, data + 4);
      SEEKSIM_THROW_UNLESS(width >= 1 && height >= 1 && width * height <= kMaxImagePixels,
                           path << ": the PNG is " << width << " x " << height << " pixels; the limit is 1 to " << kMaxImagePixels << " pixels");
      const int depth = static_cast<unsigned char>(bytes[data + 8]), colour = static_cast<unsigned char>(bytes[data + 9]);
      const int bits = BitsPerPixel(colour, depth);
      SEEKSIM_THROW_UNLESS(bits > 0, path << ": the PNG's colour type " << colour << " at " << depth << " bits is not one PNG allows");
      interlaced = bytes[data + 12] != 0;
      expected = height * (1 + (width * bits + 7) / 8);
    } else if (type == "IDAT") {
      idat.append(bytes, data, length);
    } else if (type == "IEND") {
      ended = true;
    }
    at = data + length + 4;
  }
  SEEKSIM_THROW_UNLESS(!idat.empty(), path << ": the PNG has no image data (no IDAT chunk)");
  // An interlaced image's seven passes inflate to more than the plain rows; bound it loosely.
  const std::int64_t inflated = InflatedSize(idat, 2 * expected + 64);
  SEEKSIM_THROW_UNLESS(inflated >= 0, path << ": the PNG's image data is not a whole compressed stream (the file is damaged)");
  SEEKSIM_THROW_UNLESS(interlaced ? inflated >= expected : inflated == expected,
                       path << ": the PNG's image data inflates to " << inflated << " bytes; its " << width << " x " << height << " header needs " << expected);
  return cv::Size(static_cast<int>(width), static_cast<int>(height));
}

cv::Mat ReadImageFile(const std::string& path, int flags, const std::string& what) {
  const std::string bytes = ReadTextFile(path, what);
  SEEKSIM_THROW_UNLESS(!bytes.empty(), what << " '" << path << "' is empty");
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPngSignature, 8) == 0) {
    CheckPngBytes(bytes, path);
  } else {
    const std::string ext = std::filesystem::path(path).extension().string();
    SEEKSIM_THROW_UNLESS(ext != ".png", path << ": not a PNG file (no PNG signature)");
  }
  cv::Mat image;
  try {
    image = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())), flags);
  } catch (const cv::Exception& e) {
    SEEKSIM_THROW(path << ": OpenCV cannot decode the " << what << ": " << e.err);
  }
  SEEKSIM_THROW_UNLESS(!image.empty(), path << ": not a readable " << what << " (OpenCV cannot decode it)");
  return image;
}

}  // namespace seeksim::sim
