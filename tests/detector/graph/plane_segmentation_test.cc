#include "detector/graph/plane_segmentation.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <limits>
#include <opencv2/imgcodecs.hpp>

#include "detector/fusion/fusion_detector.h"
#include "detector/graph/scene_graph.h"
#include "scenarios/derived_seed.h"
#include "scenarios/frame_source.h"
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

// A drawer view (seeksim generate, drawer_detection frame 9: rendered here, so a change of the scene
// or the renderer may stop it from reproducing) on which PCL's region-boundary tracer walked forever
// before the cloud got its one-pixel border of no returns. Run in a child process so
// that a regression fails in a minute instead of hanging the suite.
TEST(PlaneSegmentationRegressionTest, ARegionAtTheImageBorderDoesNotHang) {
  std::unique_ptr<scenarios::FrameSource> source = scenarios::MakeFrameSource(scenarios::OpenScenario("drawer_detection"));
  const sim::RgbdFrame frame = source->Render(9, scenarios::DerivedSeed(1, 9)).frame;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const SceneGraph graph = SceneGraph::Build(frame);
    _exit(graph.nodes().empty() ? 2 : 0);
  }
  int status = 0;
  bool ended = false;
  for (int i = 0; i < 600 && !ended; ++i) {
    ended = waitpid(child, &status, WNOHANG) == child;
    if (!ended) usleep(100000);
  }
  if (!ended) {
    kill(child, SIGKILL);
    waitpid(child, &status, 0);
    FAIL() << "the scene graph (plane segmentation on the 2x grid) did not finish in 60 s";
  }
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
}

}  // namespace
}  // namespace seeksim::detector::graph
