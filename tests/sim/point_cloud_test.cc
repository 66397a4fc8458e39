#include "sim/point_cloud.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "sim/check.h"
#include "sim/renderer.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::sim {
namespace {

using testing::SceneXml;

class PointCloudTest : public testing::MujocoTest {};

// A table (top at z = 0.75) seen obliquely by a camera in front of and above it.
const char* kTableScene = R"(
  <body name="table" pos="1.0 0 0.375">
    <geom name="table_top" type="box" size="0.6 0.4 0.375" rgba="0.7 0.5 0.3 1"/>
  </body>
  <camera name="eye" pos="0 0 1.4" xyaxes="0 -1 0 0.6 0 0.8" fovy="50"/>)";

TEST_F(PointCloudTest, BaseFrameCloudOfATableTopIsFlatAtTheTableHeight) {
  World world = World::FromString(SceneXml(kTableScene));
  Renderer renderer(world);
  const RgbdFrame frame = renderer.Render(world, "eye");
  const PointCloud::Ptr cloud = CloudInBase(frame);
  ASSERT_EQ(cloud->width, 640u);
  ASSERT_EQ(cloud->height, 480u);
  EXPECT_FALSE(cloud->is_dense);
  const int top = world.geom_id("table_top");
  int n = 0;
  double worst = 0;
  for (int v = 0; v < frame.height(); ++v) {
    for (int u = 0; u < frame.width(); ++u) {
      if (frame.geom_labels.at<int>(v, u) != top) continue;
      const pcl::PointXYZRGB& p = (*cloud)(u, v);
      // Only the upward face: points well inside the top's footprint, above its front edge.
      if (!(p.z > 0.7f) || std::abs(p.x - 1.0f) > 0.55f || std::abs(p.y) > 0.35f) continue;
      worst = std::max(worst, std::abs(p.z - 0.75));
      ++n;
    }
  }
  EXPECT_GT(n, 20000);
  EXPECT_LT(worst, 0.002);
}

TEST_F(PointCloudTest, CameraFrameCloudKeepsDepthAsZAndNanForInvalid) {
  World world = World::FromString(SceneXml(kTableScene));
  Renderer renderer(world);
  RgbdFrame frame = renderer.Render(world, "eye");
  frame.depth.at<float>(5, 7) = NAN;
  const PointCloud::Ptr cloud = CloudInCamera(frame);
  EXPECT_TRUE(std::isnan((*cloud)(7, 5).x));
  const pcl::PointXYZRGB& p = (*cloud)(320, 240);
  EXPECT_FLOAT_EQ(p.z, frame.depth.at<float>(240, 320));
  EXPECT_EQ(p.r, frame.rgb.at<cv::Vec3b>(240, 320)[0]);
}

TEST_F(PointCloudTest, PcdRoundTrip) {
  World world = World::FromString(SceneXml(kTableScene));
  Renderer renderer(world);
  RenderOptions small;
  small.width = 64;
  small.height = 48;
  const PointCloud::Ptr cloud = CloudInBase(renderer.Render(world, "eye", small));
  const std::string path = ::testing::TempDir() + "/cloud_roundtrip.pcd";
  SavePcd(*cloud, path);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const PointCloud::Ptr back = LoadPcd(path);
  ASSERT_EQ(back->size(), cloud->size());
  EXPECT_EQ(back->width, 64u);
  EXPECT_FLOAT_EQ((*back)(30, 20).z, (*cloud)(30, 20).z);
  EXPECT_THROW(LoadPcd("/no/such.pcd"), Error);
}

}  // namespace
}  // namespace seeksim::sim
