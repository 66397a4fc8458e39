#include "sim/renderer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/check.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::sim {
namespace {

using ::testing::HasSubstr;
using testing::SceneXml;

class RendererTest : public testing::MujocoTest {};

// A camera 1 m above the floor looking straight down (MuJoCo cameras look along -z),
// a box whose top is 0.7 m below the camera, and a red marker in the image's top half.
const char* kDownScene = R"(
  <camera name="down" pos="0 0 1" fovy="60"/>
  <geom name="box" type="box" pos="0.0 0.0 0.15" size="0.05 0.05 0.15" rgba="0 0 1 1"/>
  <geom name="marker" type="box" pos="0 0.22 0.01" size="0.03 0.03 0.01" rgba="1 0 0 1"/>)";

TEST_F(RendererTest, PlaneAndBoxReadTheirAnalyticDepthWithinOneMillimetre) {
  World world = World::FromString(SceneXml(kDownScene));
  Renderer renderer(world);
  RenderOptions options;
  options.width = 320;
  options.height = 240;
  const RgbdFrame frame = renderer.Render(world, "down", options);
  ASSERT_EQ(frame.depth.rows, 240);
  ASSERT_EQ(frame.depth.cols, 320);
  // The floor is perpendicular to the optical axis: depth along the axis is 1.000 m everywhere on it.
  int floor_pixels = 0;
  for (int v = 0; v < frame.depth.rows; ++v) {
    for (int u = 0; u < frame.depth.cols; ++u) {
      if (frame.geom_labels.at<int>(v, u) != world.geom_id("floor")) continue;
      ASSERT_NEAR(frame.depth.at<float>(v, u), 1.000, 0.001) << "pixel " << u << "," << v;
      ++floor_pixels;
    }
  }
  EXPECT_GT(floor_pixels, 30000);
  // Box top at z = 0.3: 0.700 m from the camera, at the image centre.
  EXPECT_NEAR(frame.depth.at<float>(120, 160), 0.700, 0.001);
  EXPECT_EQ(frame.geom_labels.at<int>(120, 160), world.geom_id("box"));
  EXPECT_EQ(frame.body_labels.at<int>(120, 160), 0);  // the world body owns static geoms
}

TEST_F(RendererTest, RowZeroIsTheTopOfTheImage) {
  World world = World::FromString(SceneXml(kDownScene));
  Renderer renderer(world);
  const RgbdFrame frame = renderer.Render(world, "down");
  // The marker is at +y in the world; the MuJoCo camera's up (+y) is world +y,
  // so the marker is in the top half of a top-first image.
  const int marker = world.geom_id("marker");
  int top = 0, bottom = 0;
  cv::Point first(-1, -1);
  for (int v = 0; v < frame.height(); ++v) {
    for (int u = 0; u < frame.width(); ++u) {
      if (frame.geom_labels.at<int>(v, u) != marker) continue;
      (v < frame.height() / 2 ? top : bottom)++;
      if (first.x < 0) first = cv::Point(u, v + 5);
    }
  }
  EXPECT_GT(top, 100);
  EXPECT_EQ(bottom, 0);
  // And it is red there, in R-G-B byte order.
  const cv::Vec3b px = frame.rgb.at<cv::Vec3b>(first);
  EXPECT_GT(px[0], 2 * px[2]);
}

TEST_F(RendererTest, KnownPointProjectsToAPixelLabelledWithItsGeom) {
  World world = World::FromString(SceneXml(R"(
    <camera name="tilted" pos="-1.2 0.3 1.1" xyaxes="0.3 -1 0 0.6 0.2 1" fovy="50"/>
    <geom name="ball" type="sphere" pos="0.2 -0.1 0.4" size="0.06" rgba="0 1 0 1"/>)"));
  Renderer renderer(world);
  const RgbdFrame frame = renderer.Render(world, "tilted");
  const Eigen::Vector3d p_B(0.2, -0.1, 0.4);  // the ball's centre
  const Eigen::Vector3d p_C = frame.X_BC.inverse() * p_B;
  const auto uv = frame.intrinsics.Project(p_C);
  ASSERT_TRUE(uv.has_value());
  const int u = static_cast<int>(std::lround(uv->x())), v = static_cast<int>(std::lround(uv->y()));
  ASSERT_TRUE(u >= 0 && v >= 0 && u < frame.width() && v < frame.height()) << u << "," << v;
  EXPECT_EQ(frame.geom_labels.at<int>(v, u), world.geom_id("ball"));
  // The surface seen along the ray to the centre lies one radius in front of it; depth is
  // that distance's component along the optical axis (within a pixel's slack).
  EXPECT_NEAR(frame.depth.at<float>(v, u), (p_C.norm() - 0.06) * p_C.z() / p_C.norm(), 0.002);
  const cv::Vec3b rgb = frame.rgb.at<cv::Vec3b>(v, u);
  EXPECT_GT(rgb[1], 2 * rgb[0]);  // green: R-G-B order
}

TEST_F(RendererTest, BackgroundHasNoDepthAndNoLabel) {
  World world = World::FromString(R"(<mujoco><visual><global offwidth="640" offheight="480"/></visual>
    <worldbody><light pos="0 0 3"/><camera name="sky" pos="0 0 1" xyaxes="1 0 0 0 0 1"/></worldbody></mujoco>)");
  Renderer renderer(world);
  const RgbdFrame frame = renderer.Render(world, "sky");
  EXPECT_TRUE(std::isnan(frame.depth.at<float>(10, 10)));
  EXPECT_EQ(frame.geom_labels.at<int>(10, 10), -1);
  EXPECT_EQ(frame.body_labels.at<int>(10, 10), -1);
}

TEST_F(RendererTest, SameStateRendersIdenticalFrames) {
  World world = World::FromString(SceneXml(kDownScene));
  Renderer renderer(world);
  const RgbdFrame a = renderer.Render(world, "down");
  const RgbdFrame b = renderer.Render(world, "down");
  EXPECT_EQ(cv::norm(a.rgb, b.rgb, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(a.geom_labels, b.geom_labels, cv::NORM_INF), 0);
  // NaN-safe depth comparison: identical bytes.
  EXPECT_EQ(0, std::memcmp(a.depth.data, b.depth.data, a.depth.total() * sizeof(float)));
}

// A colour-only camera's frame: the same colour image and labels, no depth, and the next frame
// into the same buffers has its depth again.
TEST_F(RendererTest, AFrameWithoutDepthHasTheSameColourAndNoDepth) {
  World world = World::FromString(SceneXml(kDownScene));
  Renderer renderer(world);
  const RgbdFrame full = renderer.Render(world, "down");
  RenderOptions colour_only;
  colour_only.depth = false;
  RgbdFrame frame;
  renderer.Render(world, world.camera_id("down"), colour_only, frame);
  EXPECT_TRUE(frame.depth.empty());
  EXPECT_EQ(cv::norm(full.rgb, frame.rgb, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(full.geom_labels, frame.geom_labels, cv::NORM_INF), 0);
  renderer.Render(world, world.camera_id("down"), RenderOptions{}, frame);
  ASSERT_EQ(frame.depth.size(), full.depth.size());
  EXPECT_EQ(0, std::memcmp(full.depth.data, frame.depth.data, full.depth.total() * sizeof(float)));
}

TEST_F(RendererTest, LightScaleDarkensTheImage) {
  World world = World::FromString(SceneXml(kDownScene));
  Renderer renderer(world);
  RenderOptions dim;
  dim.light_scale = 0.2;
  const double bright = cv::mean(renderer.Render(world, "down").rgb)[0];
  const double dark = cv::mean(renderer.Render(world, "down", dim).rgb)[0];
  EXPECT_LT(dark, 0.6 * bright);
}

TEST_F(RendererTest, FramePoseIsTheOpticalFrame) {
  World world = World::FromString(SceneXml(kDownScene));
  Renderer renderer(world);
  const RgbdFrame frame = renderer.Render(world, "down");
  EXPECT_TRUE(frame.X_BC.translation().isApprox(Eigen::Vector3d(0, 0, 1)));
  // Looking down: optical z is world -z; image down (optical y) is world -y.
  EXPECT_TRUE((frame.X_BC.linear().col(2)).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE((frame.X_BC.linear().col(1)).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_EQ(frame.camera, "down");
}

TEST_F(RendererTest, OversizeResolutionAndUnknownCameraAreClearErrors) {
  World world = World::FromString(SceneXml(kDownScene));
  Renderer renderer(world);
  EXPECT_EQ(renderer.max_width(), 1280);
  EXPECT_EQ(renderer.max_height(), 960);
  RenderOptions big;
  big.width = 1281;
  big.height = 960;
  try {
    renderer.Render(world, "down", big);
    FAIL() << "oversize render did not throw";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("1281x960 exceeds the offscreen buffer 1280x960"));
  }
  RenderOptions max;
  max.width = 1280;
  max.height = 960;
  EXPECT_EQ(renderer.Render(world, "down", max).width(), 1280);
  try {
    renderer.Render(world, "nope");
    FAIL() << "unknown camera did not throw";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown camera 'nope'"));
  }
  RenderOptions nan_light;
  nan_light.light_scale = NAN;
  EXPECT_THROW(renderer.Render(world, "down", nan_light), Error);
}

TEST_F(RendererTest, RefusesAWorldOfAnotherModel) {
  World a = World::FromString(SceneXml(kDownScene));
  World b = World::FromString(SceneXml(kDownScene));
  Renderer renderer(a);
  EXPECT_THROW(renderer.Render(b, "down"), Error);
}

// A silhouette is the geoms drawn alone on any window of the image plane: over the image it is the
// label pass's mask where nothing hides them, a window shifted by (dx, dy) shows the same pixels
// shifted, and a window beyond the image (here 3x it, drawn in tiles larger than no buffer) holds
// what the image truncates.
TEST_F(RendererTest, SilhouetteWindowsAgreeWithTheLabelPassAndEachOther) {
  World world = World::FromString(SceneXml(R"(
    <camera name="down" pos="0 0 1" fovy="60"/>
    <geom name="box" type="box" pos="0.0 0.0 0.15" size="0.05 0.05 0.15" rgba="0 0 1 1"/>
    <geom name="edge" type="box" pos="0.72 0.1 0.02" size="0.1 0.04 0.02" rgba="1 0 0 1"/>)"));
  Renderer renderer(world);
  RenderOptions options;
  options.width = 640;
  options.height = 480;
  const RgbdFrame frame = renderer.Render(world, "down", options);
  const int camera = world.camera_id("down"), box = world.geom_id("box"), edge = world.geom_id("edge");
  const cv::Mat whole = renderer.RenderSilhouette(world, camera, 640, 480, cv::Rect(0, 0, 640, 480), {box});
  const cv::Mat labels = (frame.geom_labels == box);
  EXPECT_GT(cv::countNonZero(whole), 2000);
  EXPECT_EQ(cv::countNonZero(whole != labels), 0);
  // A window around the box, shifted off the origin.
  const cv::Rect window(280, 190, 90, 110);
  const cv::Mat part = renderer.RenderSilhouette(world, camera, 640, 480, window, {box});
  EXPECT_EQ(cv::countNonZero(part != whole(window)), 0);
  // The red box sticks out of the image's right side: the 3x canvas (1920x1440 > the 1280x960 buffer)
  // holds it all, and agrees with the image where they overlap.
  const cv::Mat canvas = renderer.RenderSilhouette(world, camera, 640, 480, cv::Rect(-640, -480, 1920, 1440), {edge});
  const cv::Mat inside = renderer.RenderSilhouette(world, camera, 640, 480, cv::Rect(0, 0, 640, 480), {edge});
  EXPECT_EQ(cv::countNonZero(canvas(cv::Rect(640, 480, 640, 480)) != inside), 0);
  EXPECT_GT(cv::countNonZero(canvas), cv::countNonZero(inside) + 500);
  EXPECT_GT(cv::countNonZero(inside), 500);
  EXPECT_THROW(renderer.RenderSilhouette(world, camera, 640, 480, cv::Rect(0, 0, 0, 10), {box}), Error);
  EXPECT_THROW(renderer.RenderSilhouette(world, camera, 640, 480, cv::Rect(0, 0, 10, 10), {world.model().ngeom}), Error);
}

// The frame's pixels are MuJoCo's own (mjr_readPixels of RGB and float depth, as RenderRaw reads
// them) bit for bit, though the renderer reads the buffer directly.
TEST_F(RendererTest, TheFramesPixelsAreMujocosReadbackBitForBit) {
  World world = World::FromString(SceneXml(kDownScene));
  Renderer renderer(world);
  const int w = 320, h = 240, camera = world.camera_id("down");
  RenderOptions options;
  options.width = w;
  options.height = h;
  const RgbdFrame frame = renderer.Render(world, camera, options);
  std::vector<unsigned char> rgb(3 * w * h);
  std::vector<float> raw(w * h);
  renderer.RenderRaw(world, camera, w, h, rgb.data(), raw.data());
  const double near = world.model().stat.extent * world.model().vis.map.znear;
  const double far = world.model().stat.extent * world.model().vis.map.zfar;
  const float n = static_cast<float>(near), k = 1.0f - static_cast<float>(near / far);
  int rgb_differ = 0, depth_differ = 0, finite = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const size_t src = static_cast<size_t>(h - 1 - v) * w + u;
      const cv::Vec3b c = frame.rgb.at<cv::Vec3b>(v, u);
      rgb_differ += c[0] != rgb[3 * src] || c[1] != rgb[3 * src + 1] || c[2] != rgb[3 * src + 2];
      const float z = frame.depth.at<float>(v, u);
      if (raw[src] >= 1.0f) {
        depth_differ += !std::isnan(z);
      } else {
        ++finite;
        depth_differ += z != n / (1.0f - raw[src] * k);
      }
    }
  }
  EXPECT_EQ(rgb_differ, 0);
  EXPECT_EQ(depth_differ, 0);
  EXPECT_GT(finite, w * h / 2);
}

// The label pass leaves out the geoms wholly outside the view. Boxes in a ring around the view's
// edge (some inside, some straddling it, some beyond it) and a ball behind the camera: every pixel
// where a geom drawn alone is the nearest surface carries its label, no label lies outside its
// geom's silhouette, and the labelled pixels are the union of the silhouettes.
TEST_F(RendererTest, TheLabelPassCullsOnlyGeomsOutsideTheView) {
  std::string body = R"(<camera name="down" pos="0 0 1" fovy="60"/>)";
  std::vector<std::string> names;
  for (int i = 0; i < 24; ++i) {
    const double a = 2 * M_PI * i / 24, r = 0.45 + 0.12 * (i % 3);  // the view's half width at the floor is 0.58 m
    const std::string name = "ring" + std::to_string(i);
    names.push_back(name);
    body += "<geom name=\"" + name + "\" type=\"box\" pos=\"" + std::to_string(r * std::cos(a)) + " " +
            std::to_string(r * std::sin(a)) + " 0.05\" size=\"0.04 0.04 0.05\" rgba=\"0 0.5 1 1\"/>";
  }
  body += R"(<geom name="behind" type="sphere" pos="0 0 1.3" size="0.1"/>)";
  World world = World::FromString(SceneXml(body));
  Renderer renderer(world);
  RenderOptions options;
  options.width = 320;
  options.height = 240;
  const RgbdFrame frame = renderer.Render(world, "down", options);
  const int camera = world.camera_id("down");
  std::vector<int> all;
  int straddling = 0;
  for (const std::string& name : names) {
    const int g = world.geom_id(name);
    all.push_back(g);
    cv::Mat depth;
    const cv::Mat alone = renderer.RenderSilhouette(world, camera, 320, 240, cv::Rect(0, 0, 320, 240), {g}, &depth);
    const cv::Mat nearest = alone & (cv::abs(depth - frame.depth) < 1e-5);
    EXPECT_EQ(cv::countNonZero(nearest & (frame.geom_labels != g)), 0) << name;
    EXPECT_EQ(cv::countNonZero((frame.geom_labels == g) & ~alone), 0) << name;
    const int shown = cv::countNonZero(frame.geom_labels == g);
    straddling += shown > 0 && (cv::countNonZero(alone.col(0)) > 0 || cv::countNonZero(alone.col(319)) > 0 ||
                                cv::countNonZero(alone.row(0)) > 0 || cv::countNonZero(alone.row(239)) > 0);
  }
  EXPECT_GE(straddling, 4);
  all.push_back(world.geom_id("floor"));
  all.push_back(world.geom_id("behind"));
  const cv::Mat any = renderer.RenderSilhouette(world, camera, 320, 240, cv::Rect(0, 0, 320, 240), all);
  EXPECT_EQ(cv::countNonZero(any != (frame.geom_labels >= 0)), 0);
  EXPECT_EQ(cv::countNonZero(frame.geom_labels == world.geom_id("behind")), 0);
}

// Renderers share the process's GL context: each draws its own scene into its own buffer, whichever
// drew or was made last.
TEST_F(RendererTest, RenderersTakingTurnsEachDrawTheirOwnScene) {
  World a = World::FromString(SceneXml(kDownScene), "a");
  World b = World::FromString(SceneXml(R"(<camera name="down" pos="0 0 1" fovy="60"/>
    <geom name="ball" type="sphere" pos="0.1 0 0.2" size="0.1" rgba="0 1 0 1"/>)"), "b");
  RenderOptions options;
  options.width = 160;
  options.height = 120;
  for (const bool labels : {false, true}) {
    options.labels = labels;
    Renderer first(a);
    const RgbdFrame alone = first.Render(a, "down", options);
    Renderer second(b);
    const RgbdFrame after_made = first.Render(a, "down", options);
    const RgbdFrame other = second.Render(b, "down", options);
    const RgbdFrame after_drawn = first.Render(a, "down", options);
    auto differing = [](const cv::Mat& x, const cv::Mat& y) { return cv::countNonZero(cv::Mat(x != y).reshape(1)); };
    EXPECT_EQ(differing(alone.rgb, after_made.rgb), 0) << "labels " << labels;
    EXPECT_EQ(differing(alone.rgb, after_drawn.rgb), 0) << "labels " << labels;
    EXPECT_EQ(differing(alone.depth, after_drawn.depth), 0) << "labels " << labels;
    EXPECT_GT(differing(alone.rgb, other.rgb), 1000) << "labels " << labels;
  }
}

}  // namespace
}  // namespace seeksim::sim
