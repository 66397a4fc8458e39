#include "detector/graph/plane_segmentation.h"

#include <gtest/gtest.h>

#include <limits>
#include <opencv2/imgcodecs.hpp>

#include "detector/fusion/fusion_detector.h"
#include "detector/graph/scene_graph.h"
#include "sim/check.h"
#include "sim/renderer.h"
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

INSTANTIATE_TEST_SUITE_P(Methods, PlaneSegmentationTest,
                         ::testing::Values(SegmentationMethod::kPcl, SegmentationMethod::kOpenCv),
                         [](const auto& info) { return info.param == SegmentationMethod::kPcl ? "Pcl" : "OpenCv"; });

}  // namespace
}  // namespace seeksim::detector::graph
