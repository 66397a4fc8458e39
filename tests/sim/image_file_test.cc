#include "sim/image_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "tests/support/error_of.h"

namespace seeksim::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::ErrorOf;

std::string Png(const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  cv::imencode(".png", image, bytes);
  return std::string(bytes.begin(), bytes.end());
}

std::string Error(const std::string& bytes) { return ErrorOf([&] { CheckPngBytes(bytes, "f.png"); }); }

TEST(ImageFileTest, AWholePngPassesAndDecodes) {
  const cv::Mat depth(30, 40, CV_16UC1, cv::Scalar(1500));
  EXPECT_EQ(CheckPngBytes(Png(depth), "f.png"), cv::Size(40, 30));
  const fs::path file = fs::path(::testing::TempDir()) / ("image_file_" + std::to_string(::getpid()) + ".png");
  std::ofstream(file, std::ios::binary) << Png(depth);
  const cv::Mat back = ReadImageFile(file.string(), cv::IMREAD_UNCHANGED, "depth image");
  EXPECT_EQ(back.type(), CV_16UC1);
  EXPECT_EQ(cv::countNonZero(back != depth), 0);
  fs::remove(file);
}

TEST(ImageFileTest, ADamagedPngIsNamedBeforeLibpngSeesIt) {
  cv::Mat noise(30, 40, CV_8UC3);
  cv::randu(noise, 0, 255);
  const std::string png = Png(noise);
  EXPECT_THAT(Error(""), HasSubstr("not a PNG file"));
  EXPECT_THAT(Error("PNG\n\nxx"), HasSubstr("not a PNG file"));
  EXPECT_THAT(Error(png.substr(0, png.size() - 20)), HasSubstr("cut short"));
  std::string flipped = png;
  flipped[png.size() / 2] ^= 0x10;
  EXPECT_THAT(Error(flipped), HasSubstr("fails its CRC"));
  // IHDR claiming 100000 x 100000 pixels (its CRC right): refused before any pixel is allocated.
  std::string huge = png;
  for (int k = 0; k < 2; ++k) {
    const unsigned v = 100000;
    for (int b = 0; b < 4; ++b) huge[16 + 4 * k + b] = static_cast<char>((v >> (24 - 8 * b)) & 0xff);
  }
  const unsigned long crc = crc32(0, reinterpret_cast<const unsigned char*>(huge.data() + 12), 17);
  for (int b = 0; b < 4; ++b) huge[29 + b] = static_cast<char>((crc >> (24 - 8 * b)) & 0xff);
  EXPECT_THAT(Error(huge), HasSubstr("is 100000 x 100000 pixels; the limit is 1 to 67108864 pixels"));
  const fs::path text = fs::path(::testing::TempDir()) / "image_file_text.png";
  std::ofstream(text) << "PNG";
  EXPECT_THAT(ErrorOf([&] { ReadImageFile(text.string(), cv::IMREAD_COLOR); }), HasSubstr("not a PNG file"));
}

}  // namespace
}  // namespace seeksim::sim
