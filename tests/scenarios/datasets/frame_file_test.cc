#include "scenarios/datasets/frame_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "sim/files.h"
#include "sim/point_cloud.h"
#include "tests/support/error_of.h"
#include "tests/support/real_frames.h"

namespace seeksim::scenarios {
namespace {

namespace fs = std::filesystem;
using testing::ErrorOf;

// A folder of small synthetic frames: a 40x30 colour image and its 16-bit depth (a plane 1.5 m away).
class FrameFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("frame_file_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    cv::Mat bgr(30, 40, CV_8UC3, cv::Scalar(10, 20, 30));
    cv::imwrite(Path("a_rgb.png"), bgr);
    cv::Mat depth(30, 40, CV_16UC1, cv::Scalar(1500));
    depth.at<unsigned short>(0, 0) = 0;
    cv::imwrite(Path("a_depth.png"), depth);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(FrameFileTest, ReadsAColourAndDepthPairWithGivenIntrinsics) {
  FrameFileOptions o;
  o.path = Path("a_rgb.png");
  o.K = std::array<double, 4>{50, 51, 19.5, 14.5};
  const CapturedFrame f = ReadFrameFile(o);
  ASSERT_EQ(f.frame.width(), 40);
  EXPECT_TRUE(f.has_colour);
  EXPECT_FALSE(f.has_pose);
  EXPECT_EQ(f.frame.rgb.at<cv::Vec3b>(5, 5), cv::Vec3b(30, 20, 10));  // R-G-B
  EXPECT_FLOAT_EQ(f.frame.depth.at<float>(5, 5), 1.5f);
  EXPECT_TRUE(std::isnan(f.frame.depth.at<float>(0, 0)));
  EXPECT_DOUBLE_EQ(f.frame.intrinsics.fy, 51);
  EXPECT_NE(f.description.find("a_depth.png"), std::string::npos) << f.description;
}

TEST_F(FrameFileTest, FindsPclIntrinsicsXmlBesideTheFrameWithItsDepthScale) {
  sim::WriteTextAtomically("<rgb><focal_length_x>60</focal_length_x><focal_length_y>60</focal_length_y>"
                           "<principal_point_x>20</principal_point_x><principal_point_y>15</principal_point_y></rgb>"
                           "<depth><z_multiplication_factor>0.0002</z_multiplication_factor></depth>",
                           Path("intrinsics.xml"));
  FrameFileOptions o;
  o.path = Path("a_rgb.png");
  const CapturedFrame f = ReadFrameFile(o);
  EXPECT_DOUBLE_EQ(f.frame.intrinsics.fx, 60);
  EXPECT_FLOAT_EQ(f.frame.depth.at<float>(5, 5), 0.3f);  // 1500 units of 0.2 mm
  o.depth_scale = 1000;  // --depth-scale overrides the file's
  EXPECT_FLOAT_EQ(ReadFrameFile(o).frame.depth.at<float>(5, 5), 1.5f);
}

TEST_F(FrameFileTest, ReadsADepthOnlyFrameAndABopScene) {
  FrameFileOptions o;
  o.path = Path("a_depth.png");
  o.K = std::array<double, 4>{50, 50, 19.5, 14.5};
  o.depth_scale = 8000;
  const CapturedFrame d = ReadFrameFile(o);
  EXPECT_FALSE(d.has_colour);
  EXPECT_FLOAT_EQ(d.frame.depth.at<float>(5, 5), 0.1875f);
  // A BOP scene: scene_camera.json with cam_K and depth_scale (0.5 mm per unit), rgb/ and depth/.
  fs::create_directories(dir_ / "scene" / "rgb");
  fs::create_directories(dir_ / "scene" / "depth");
  fs::copy_file(Path("a_rgb.png"), Path("scene/rgb/000007.png"));
  fs::copy_file(Path("a_depth.png"), Path("scene/depth/000007.png"));
  sim::WriteTextAtomically(R"({"7": {"cam_K": [50, 0, 19.5, 0, 50, 14.5, 0, 0, 1], "depth_scale": 0.5,
                                     "cam_R_w2c": [1, 0, 0, 0, 1, 0, 0, 0, 1], "cam_t_w2c": [0, 0, -1000]}})",
                           Path("scene/scene_camera.json"));
  FrameFileOptions b;
  b.path = Path("scene");
  const CapturedFrame s = ReadFrameFile(b);
  EXPECT_FLOAT_EQ(s.frame.depth.at<float>(5, 5), 0.75f);
  EXPECT_TRUE(s.has_pose);
  EXPECT_NEAR(s.frame.X_BC.translation().z(), 1.0, 1e-9);
  b.image = 3;
  EXPECT_NE(ErrorOf([&] { ReadFrameFile(b); }).find("no image 3"), std::string::npos);
}

TEST_F(FrameFileTest, RefusesWhatIsNotAFrameNamingTheFileAndTheProblem) {
  FrameFileOptions o;
  o.path = Path("a_rgb.png");
  EXPECT_NE(ErrorOf([&] { ReadFrameFile(o); }).find("no intrinsics"), std::string::npos);
  o.K = std::array<double, 4>{50, 50, 19.5, 14.5};
  cv::imwrite(Path("b_rgb.png"), cv::Mat(20, 40, CV_8UC3, cv::Scalar(0)));
  cv::imwrite(Path("b_depth.png"), cv::Mat(30, 40, CV_16UC1, cv::Scalar(1000)));
  o.path = Path("b_rgb.png");
  EXPECT_NE(ErrorOf([&] { ReadFrameFile(o); }).find("must be the same size"), std::string::npos);
  cv::imwrite(Path("c_rgb.png"), cv::Mat(30, 40, CV_8UC3, cv::Scalar(0)));
  cv::imwrite(Path("c_depth.png"), cv::Mat(30, 40, CV_8UC1, cv::Scalar(100)));
  o.path = Path("c_rgb.png");
  const std::string eight_bit = ErrorOf([&] { ReadFrameFile(o); });
  EXPECT_NE(eight_bit.find("c_depth.png: a depth image must be 16-bit"), std::string::npos) << eight_bit;
  o.path = Path("none.png");
  EXPECT_NE(ErrorOf([&] { ReadFrameFile(o); }).find("none.png: no such file"), std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseIntrinsicsList("525,525,320"); }).find("four numbers"), std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseIntrinsicsList("0,525,320,240"); }).find("focal lengths must be > 0"), std::string::npos);
  // An unorganized cloud, and an organized one in a frame other than the optical one.
  sim::PointCloud line;
  line.width = 10;
  line.height = 1;
  line.points.resize(10);
  for (int i = 0; i < 10; ++i) line.points[i].x = line.points[i].y = 0, line.points[i].z = 1.0f + i;
  sim::SavePcd(line, Path("line.pcd"));
  o.path = Path("line.pcd");
  o.K.reset();
  EXPECT_NE(ErrorOf([&] { ReadFrameFile(o); }).find("not organized"), std::string::npos);
  sim::PointCloud grid;
  grid.width = 40;
  grid.height = 30;
  grid.points.resize(1200);
  for (int v = 0; v < 30; ++v) {
    for (int u = 0; u < 40; ++u) {
      pcl::PointXYZRGB& p = grid.points[v * 40 + u];
      p.x = 2.0f;  // every pixel at the same point: no pinhole projection
      p.y = 0.01f * u;
      p.z = 1.0f + 0.01f * v;
    }
  }
  sim::SavePcd(grid, Path("grid.pcd"));
  o.path = Path("grid.pcd");
  EXPECT_NE(ErrorOf([&] { ReadFrameFile(o); }).find("not a pinhole projection"), std::string::npos);
}

TEST(RealFrameFiles, EveryKindOfRealFrameLoadsWithItsIntrinsics) {
  SEEKSIM_REAL_FRAMES_OR_SKIP(real);
  FrameFileOptions pcd;
  pcd.path = real + "/pcl_office1/office1.pcd";
  const CapturedFrame office = ReadFrameFile(pcd);  // x y z rgb, intrinsics fitted to the points
  EXPECT_NEAR(office.frame.intrinsics.fx, 525, 0.5);
  EXPECT_NEAR(office.frame.intrinsics.cx, 320, 0.5);
  pcd.path = real + "/mosd_boxes_table/test0.pcd";
  const CapturedFrame boxes = ReadFrameFile(pcd);  // label x y z rgba
  ASSERT_FALSE(boxes.labels.empty());
  double lo = 0, hi = 0;
  cv::minMaxLoc(boxes.labels, &lo, &hi);
  EXPECT_EQ(hi, 30);  // two objects: labels 20 and 30
  FrameFileOptions png;  // the same frame as a colour + depth pair with intrinsics.xml beside it
  png.path = real + "/pcl_kinect_grabber/frame_20121214T142255.814212_rgb.png";
  const CapturedFrame pair = ReadFrameFile(png);
  pcd.path = real + "/pcl_kinect_grabber/frame_20121214T142255.814212.pcd";
  const CapturedFrame cloud = ReadFrameFile(pcd);
  EXPECT_DOUBLE_EQ(pair.frame.intrinsics.fx, 525);
  EXPECT_NEAR(pair.frame.depth.at<float>(240, 320), cloud.frame.depth.at<float>(240, 320), 0.0006);
  FrameFileOptions tum;  // TUM: depth through associations.txt, 5000 units per metre
  tum.path = real + "/tum_fr1_xyz/rgb/1305031102.175304.png";
  tum.K = std::array<double, 4>{525, 525, 319.5, 239.5};
  tum.depth_scale = 5000;
  EXPECT_NE(ReadFrameFile(tum).description.find("1305031102.160407.png"), std::string::npos);
}

}  // namespace
}  // namespace seeksim::scenarios
