#include "detector/graph/plane_segmentation.h"

#include <gtest/gtest.h>

#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "detector/fusion/fusion_detector.h"
#include "detector/graph/scene_graph.h"
#include "sim/check.h"
#include "sim/renderer.h"
#include "sim/sensor_noise.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::detector::graph {
namespace {

class PlaneSegmentationTest : public testing::MujocoTest, public ::testing::WithParamInterface<SegmentationMethod> {};

TEST(SegmentationOptionsTest, DefaultsAreValidAndBadValuesNamed) {
  EXPECT_NO_THROW(SegmentationOptions().Validate());
  EXPECT_NO_THROW(fusion::FusionOptions().Validate());
  SegmentationOptions o;
  o.downsample = 0;
  EXPECT_THROW(o.Validate(), Error);
  o = SegmentationOptions();
  o.angular_threshold_deg = 95;
  EXPECT_THROW(o.Validate(), Error);
}

// A box on the floor seen obliquely: both methods find the floor and the box's
// top as planes with the right normals, and the graph measures the top's size.
TEST_P(PlaneSegmentationTest, FindsTheFloorAndABoxTop) {
  sim::World world = sim::World::FromString(testing::SceneXml(R"(
    <geom name="box" type="box" pos="1.2 0 0.2" size="0.25 0.2 0.2"/>
    <camera name="eye" pos="0 0 1.2" xyaxes="0 -1 0 0.6 0 0.8" fovy="45"/>)"));
  sim::Renderer renderer(world);
  SegmentationOptions o;
  o.method = GetParam();
  const SceneGraph g = SceneGraph::Build(renderer.Render(world, "eye"), o);
  bool floor = false, top = false;
  for (const SurfaceNode& n : g.nodes()) {
    if (n.normal_B.z() < 0.99) continue;
    if (std::abs(n.centroid_B.z()) < 0.01) floor = true;
    if (std::abs(n.centroid_B.z() - 0.4) < 0.01) {
      top = true;
      EXPECT_NEAR(n.extent1, 0.5, 0.03);
      EXPECT_NEAR(n.extent2, 0.4, 0.03);
    }
  }
  EXPECT_TRUE(floor);
  EXPECT_TRUE(top);
}

// Pixel sizes are for a 640-pixel-wide frame: another width scales them so that the grid and the
// smallest plane keep their share of the view; options in the frame's own pixels stay as they are.
TEST(SegmentationOptionsTest, PixelSizesScaleWithTheFrameWidth) {
  const SegmentationOptions o;
  const SegmentationOptions same = o.ForWidth(640), half = o.ForWidth(320), twice = o.ForWidth(1280);
  EXPECT_EQ(same.downsample, o.downsample);
  EXPECT_EQ(same.min_inliers, o.min_inliers);
  EXPECT_EQ(half.downsample, 1);
  EXPECT_EQ(twice.downsample, 4);
  for (const SegmentationOptions& s : {same, half, twice}) {
    EXPECT_EQ(s.reference_width, 0);
    EXPECT_EQ(s.OnDownsampledGrid().min_inliers, o.OnDownsampledGrid().min_inliers);
    EXPECT_DOUBLE_EQ(s.OnDownsampledGrid().normal_smoothing, o.OnDownsampledGrid().normal_smoothing);
    EXPECT_EQ(s.ForWidth(100).downsample, s.downsample);  // already in pixels of its frame
  }
  EXPECT_EQ(o.ForWidth(8000).downsample, 8);
  EXPECT_EQ(o.ForWidth(16).downsample, 1);
  SegmentationOptions bad;
  bad.reference_width = -1;
  EXPECT_THROW(bad.Validate(), Error);
}

// The normals are estimated in bands of rows, one per thread: the planes are those of one pass
// over the image, label for label, whatever the number of bands (on a noisy frame of several surfaces
// at several depths, so that every band holds planes and their borders).
TEST(PlaneSegmentationBandsTest, ThePlanesDoNotDependOnTheNumberOfBands) {
  sim::World world = sim::World::FromString(testing::SceneXml(R"(
    <geom name="box" type="box" pos="1.2 0 0.2" size="0.25 0.2 0.2"/>
    <geom name="slab" type="box" pos="1.6 0.45 0.35" size="0.15 0.2 0.35" euler="0 0 0.6"/>
    <geom name="wall" type="box" pos="2.4 0 1" size="0.05 2 1"/>
    <camera name="eye" pos="0 0 1.2" xyaxes="0 -1 0 0.6 0 0.8" fovy="60"/>)"));
  sim::Renderer renderer(world);
  sim::RgbdFrame frame = renderer.Render(world, "eye");
  std::mt19937_64 rng(3);
  sim::ApplySensorNoise(sim::SensorNoiseOptions::Xtion(), rng, frame);
  SegmentationOptions o;
  const sim::SensorFrame grid = Subsample(frame, o.downsample);
  o.normal_bands = 1;
  const PlaneSegments one = SegmentPlanes(grid, o.OnDownsampledGrid());
  for (int bands : {2, 3, 5}) {
    o.normal_bands = bands;
    const PlaneSegments banded = SegmentPlanes(grid, o.OnDownsampledGrid());
    EXPECT_EQ(banded.count, one.count) << bands << " bands";
    EXPECT_EQ(cv::countNonZero(banded.labels != one.labels), 0) << bands << " bands";
  }
  EXPECT_GE(one.count, 4);
}

INSTANTIATE_TEST_SUITE_P(Methods, PlaneSegmentationTest,
                         ::testing::Values(SegmentationMethod::kPcl, SegmentationMethod::kOpenCv, SegmentationMethod::kCells),
                         [](const auto& info) {
                           return info.param == SegmentationMethod::kPcl ? "Pcl" : info.param == SegmentationMethod::kOpenCv ? "OpenCv" : "Cells";
                         });

}  // namespace
}  // namespace seeksim::detector::graph
