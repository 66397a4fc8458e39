#include "sim/video_file.h"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "sim/check.h"

namespace seeksim::sim {
namespace {

namespace fs = std::filesystem;

std::string Fresh(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("video_file_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return (dir / "out.mp4").string();
}

cv::Mat Frame(int i) { return cv::Mat(120, 160, CV_8UC3, cv::Scalar(10 * i, 255 - 10 * i, 128)); }

bool VideoIoLoaded() { return dlopen("libopencv_videoio.so.406", RTLD_NOW | RTLD_NOLOAD) != nullptr; }

// The process loads videoio (and its FFmpeg and GStreamer libraries) only when it opens a video.
// The first test of this binary, so that no other test of it has opened one yet.
TEST(VideoFileTest, VideoIoIsLoadedOnlyOnceAVideoIsOpened) {
  EXPECT_FALSE(VideoIoLoaded());
  VideoFile video(Fresh("loaded"), 10, cv::Size(160, 120));
  EXPECT_TRUE(VideoIoLoaded());
}

TEST(VideoFileTest, AFinishedVideoIsRenamedToItsPathAndNoPartLeft) {
  const std::string path = Fresh("finished");
  VideoFile video(path, 10, cv::Size(160, 120));
  for (int i = 0; i < 10; ++i) video.Write(Frame(i));
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::exists(path + ".partial.mp4"));
  video.Finish();
  EXPECT_GT(fs::file_size(path), 1000u);
  EXPECT_FALSE(fs::exists(path + ".partial.mp4"));
  EXPECT_THROW(video.Write(Frame(0)), Error);
}

TEST(VideoFileTest, AnUnfinishedVideoLeavesNothing) {
  const std::string path = Fresh("unfinished");
  {
    VideoFile video(path, 10, cv::Size(160, 120));
    video.Write(Frame(1));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".partial.mp4"));
}

TEST(VideoFileTest, BadRatesSizesAndFramesAreClearErrors) {
  const std::string path = Fresh("bad");
  EXPECT_THROW(VideoFile(path, 0, cv::Size(160, 120)), Error);
  EXPECT_THROW(VideoFile(path, 10, cv::Size(0, 120)), Error);
  EXPECT_THROW(VideoFile((fs::path(path).parent_path() / "missing" / "out.mp4").string(), 10, cv::Size(160, 120)), Error);
  VideoFile video(path, 10, cv::Size(160, 120));
  EXPECT_THROW(video.Write(cv::Mat(60, 80, CV_8UC3, cv::Scalar(0))), Error);
  EXPECT_THROW(video.Write(cv::Mat(120, 160, CV_8UC1, cv::Scalar(0))), Error);
  EXPECT_NE(VideoFile::PluginPath().find("seeksim_video"), std::string::npos);
}

}  // namespace
}  // namespace seeksim::sim
