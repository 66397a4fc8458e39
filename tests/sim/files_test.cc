#include "sim/files.h"

#include <gtest/gtest.h>
#include <gmock/gmock.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "sim/check.h"
#include "sim/point_cloud.h"
#include "tests/support/error_of.h"

namespace seeksim::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using testing::ErrorOf;

// Nothing but the named files in `dir`: no temporary left behind.
std::vector<std::string> Names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(FilesTest, OnlyRegularFilesUnderTheLimitAreRead) {
  const fs::path dir = fs::path(::testing::TempDir()) / "files_read";
  fs::create_directories(dir);
  std::ofstream(dir / "small.txt") << "twelve bytes";
  EXPECT_EQ(ReadTextFile((dir / "small.txt").string()), "twelve bytes");
  EXPECT_THAT(ErrorOf([&] { ReadTextFile("/dev/zero", "order file"); }), HasSubstr("order file '/dev/zero' is not a regular file"));
  EXPECT_THAT(ErrorOf([&] { ReadTextFile(dir.string(), "template file"); }), HasSubstr("is a directory, not a file"));
  EXPECT_THAT(ErrorOf([&] { ReadTextFile((dir / "none").string()); }), HasSubstr("none': no such file"));
  EXPECT_THAT(ErrorOf([&] { ReadTextFile((dir / "small.txt").string(), "file", 5); }),
              HasSubstr("is 12 bytes, over the limit of 5"));
}

TEST(FilesTest, AFailedWriteLeavesNeitherTheFileNorItsTemporary) {
  const fs::path dir = fs::path(::testing::TempDir()) / "files_write";
  fs::remove_all(dir);
  fs::create_directories(dir / "sub");
  WriteTextAtomically("hello\n", (dir / "a.txt").string());
  EXPECT_EQ(ReadTextFile((dir / "a.txt").string()), "hello\n");
  // Onto a directory: named, and nothing written.
  EXPECT_THAT(ErrorOf([&] { WriteTextAtomically("x", (dir / "sub").string()); }), HasSubstr("it is a directory"));
  // Into a directory that does not exist: the cause is named.
  EXPECT_THAT(ErrorOf([&] { WriteTextAtomically("x", (dir / "none" / "b.txt").string()); }), HasSubstr("No such file or directory"));
  EXPECT_THAT(ErrorOf([&] { WriteImageAtomically(cv::Mat(), (dir / "c.png").string()); }), HasSubstr("the image is empty"));
  EXPECT_EQ(Names(dir), (std::vector<std::string>{"a.txt", "sub"}));
}

// What is not a regular file is never replaced: a character device or a FIFO is written in place,
// a link keeps pointing at its target, which is replaced.
TEST(FilesTest, ADeviceOrFifoIsWrittenInPlaceAndALinkKept) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("files_nodes_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  WriteTextAtomically("{}\n", "/dev/null");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_THAT(ErrorOf([&] { WriteTextAtomically("x", "/dev/full"); }), HasSubstr("cannot write '/dev/full': No space left on device"));
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  // A FIFO with a reader gets the bytes; without one, the write is refused at once, not waited for.
  const fs::path fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT(ErrorOf([&] { WriteTextAtomically("x", fifo.string()); }), HasSubstr("a FIFO that nobody reads"));
  std::string received;
  std::thread reader([&] { received = std::string(std::istreambuf_iterator<char>(std::ifstream(fifo).rdbuf()), {}); });
  for (int i = 0; i < 200 && ErrorOf([&] { WriteTextAtomically("through the pipe\n", fifo.string()); }) != "no error"; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  reader.join();
  EXPECT_EQ(received, "through the pipe\n");
  EXPECT_TRUE(fs::is_fifo(fifo));
  // A symbolic link: the target is written, the link stays.
  fs::create_symlink("target.json", dir / "link.json");
  WriteTextAtomically("linked\n", (dir / "link.json").string());
  EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
  EXPECT_EQ(ReadTextFile((dir / "target.json").string()), "linked\n");
  EXPECT_EQ(Names(dir), (std::vector<std::string>{"link.json", "pipe", "target.json"}));
  // A writer that writes its own file (PCL's, gnuplot's) into a device: copied in, its temporary removed.
  const std::string tmp = OutputTemporaryPath("/dev/null", "", ".tmp");
  EXPECT_FALSE(tmp.starts_with("/dev/"));
  std::ofstream(tmp) << "made by another writer";
  CommitTemporaryFile(tmp, "/dev/null", true);
  EXPECT_FALSE(fs::exists(tmp));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST(FilesTest, AFullDiskIsNamedAndLeavesNoTemporaryFile) {
  // A 64 KiB file system of our own; needs root (as CI and ./run.sh have), skipped otherwise.
  const fs::path dir = fs::path(::testing::TempDir()) / ("files_full_" + std::to_string(getpid()));
  fs::create_directories(dir);
  if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=64k") != 0) GTEST_SKIP() << "cannot mount a small tmpfs (not root)";
  const std::string big(200 * 1024, 'x');
  const std::string e = ErrorOf([&] { WriteTextAtomically(big, (dir / "big.txt").string()); });
  const cv::Mat noise(300, 300, CV_8UC3);
  cv::randu(noise, 0, 255);
  const std::string image_error = ErrorOf([&] { WriteImageAtomically(noise, (dir / "noise.png").string()); });
  PointCloud cloud(640, 480);
  const std::string cloud_error = ErrorOf([&] { SavePcd(cloud, (dir / "cloud.pcd").string()); });
  const std::vector<std::string> left = Names(dir);
  ::umount(dir.c_str());
  EXPECT_THAT(cloud_error, HasSubstr("cannot write '" + (dir / "cloud.pcd").string() + "': No space left on device"));
  EXPECT_THAT(e, HasSubstr("cannot write '" + (dir / "big.txt").string() + "': No space left on device"));
  EXPECT_THAT(image_error, HasSubstr("No space left on device"));
  EXPECT_TRUE(left.empty()) << left.front();
}

TEST(FilesTest, ASecondHolderOfADirectoryLockIsToldWhoHoldsIt) {
  const fs::path dir = fs::path(::testing::TempDir()) / "files_lock";
  fs::create_directories(dir);
  {
    const FileLock first(dir.string(), FileLock::Mode::kFailIfHeld, "--out 'x'");
    // flock locks belong to the open file: a second open, as another process makes, is refused.
    EXPECT_THAT(ErrorOf([&] { FileLock second(dir.string(), FileLock::Mode::kFailIfHeld, "--out 'x'"); }),
                HasSubstr("--out 'x' is in use by another run"));
  }
  EXPECT_NO_THROW(FileLock again(dir.string(), FileLock::Mode::kFailIfHeld, "--out 'x'"));
}

}  // namespace
}  // namespace seeksim::sim
