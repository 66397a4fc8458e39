#include "sim/frame_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "sim/check.h"
#include "sim/renderer.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::sim {
namespace {

namespace fs = std::filesystem;
using testing::SceneXml;

class FrameIoTest : public testing::MujocoTest {};

TEST(FrameIoConversionTest, DepthInMillimetresWithZeroForInvalid) {
  cv::Mat depth(1, 4, CV_32FC1);
  depth.at<float>(0, 0) = 1.0f;
  depth.at<float>(0, 1) = NAN;
  depth.at<float>(0, 2) = 0.0004f;  // rounds to 0 mm: invalid, not silently 1 mm
  depth.at<float>(0, 3) = 70.0f;    // beyond 16 bits of millimetres
  const cv::Mat mm = DepthToMillimetres(depth);
  EXPECT_EQ(mm.type(), CV_16UC1);
  EXPECT_EQ(mm.at<uint16_t>(0, 0), 1000);
  EXPECT_EQ(mm.at<uint16_t>(0, 1), 0);
  EXPECT_EQ(mm.at<uint16_t>(0, 2), 0);
  EXPECT_EQ(mm.at<uint16_t>(0, 3), 0);
}

TEST(FrameIoConversionTest, LabelsShiftByOne) {
  cv::Mat labels = (cv::Mat_<int>(1, 3) << -1, 0, 41);
  const cv::Mat png = LabelsToPng16(labels);
  EXPECT_EQ(png.at<uint16_t>(0, 0), 0);
  EXPECT_EQ(png.at<uint16_t>(0, 1), 1);
  EXPECT_EQ(png.at<uint16_t>(0, 2), 42);
}

TEST_F(FrameIoTest, WritesFiveFilesThatReadBack) {
  World world = World::FromString(SceneXml(R"(<camera name="down" pos="0 0 1.25" fovy="45"/>
      <geom name="puck" type="cylinder" pos="0 0 0.05" size="0.1 0.05"/>)"));
  Renderer renderer(world);
  const RgbdFrame frame = renderer.Render(world, "down");
  const std::string dir = ::testing::TempDir() + "/frame_io_test";
  fs::remove_all(dir);
  const WrittenFrame files = WriteFrame(frame, dir, {{"seed", 42}, {"scene", "test"}});
  for (const std::string& p : {files.rgb, files.depth, files.labels, files.cloud, files.camera}) {
    EXPECT_TRUE(fs::is_regular_file(p)) << p;
  }
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
  const cv::Mat depth = cv::imread(files.depth, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(depth.type(), CV_16UC1);
  EXPECT_EQ(depth.at<uint16_t>(240, 320), 1150);  // puck top at 0.1 m, camera at 1.25 m
  EXPECT_EQ(depth.at<uint16_t>(5, 5), 1250);
  const cv::Mat labels = cv::imread(files.labels, cv::IMREAD_UNCHANGED);
  EXPECT_EQ(labels.at<uint16_t>(240, 320), world.geom_id("puck") + 1);
  std::ifstream in(files.camera);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["seed"], 42);
  EXPECT_EQ(j["schema_version"], kCameraJsonSchemaVersion);
  EXPECT_NEAR(j["K"][0][0].get<double>(), frame.intrinsics.fx, 1e-9);
  EXPECT_NEAR(j["X_BC"][2][3].get<double>(), 1.25, 1e-9);
}

TEST_F(FrameIoTest, UnwritableDirectoryIsAnErrorNamingIt) {
  World world = World::FromString(SceneXml(R"(<camera name="down" pos="0 0 1" fovy="45"/>)"));
  Renderer renderer(world);
  RenderOptions small;
  small.width = 8;
  small.height = 8;
  const RgbdFrame frame = renderer.Render(world, "down", small);
  const std::string blocker = ::testing::TempDir() + "/frame_io_blocker";
  std::ofstream(blocker) << "a file, not a directory";
  try {
    WriteFrame(frame, blocker + "/sub", {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(blocker), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace seeksim::sim
