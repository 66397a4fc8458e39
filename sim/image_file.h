#pragma once
// Image files read the one way the project reads them: a regular file of bounded size, a PNG's
// structure checked before any pixel is decoded (the signature; IHDR first, with sides and a pixel
// count within the limit; every chunk inside the file with its CRC right; the IDAT stream inflating
// to the size IHDR promises; an IEND), then decoded by OpenCV from memory. libpng would otherwise
// print its own "Read Error" on stderr and OpenCV give only an empty image.

#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

namespace seeksim::sim {

// 8192 x 8192 pixels at most.
inline constexpr std::int64_t kMaxImagePixels = std::int64_t{1} << 26;

// The image at `path`, decoded with cv::imdecode's `flags`; `what` names it in errors ("depth image").
// Throws seeksim::Error naming the file and what is wrong with it.
cv::Mat ReadImageFile(const std::string& path, int flags, const std::string& what = "image");
// Throws naming `path` unless `bytes` is a whole, consistent PNG (see above); returns its size.
cv::Size CheckPngBytes(const std::string& bytes, const std::string& path);

}  // namespace seeksim::sim
