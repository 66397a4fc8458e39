// The frame sources of datasets/: frames that exposed bugs further down the pipeline.

#include "scenarios/datasets/frame_source.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "detector/graph/scene_graph.h"
#include "scenarios/experiments/derived_seed.h"
#include "scenarios/experiments/scenario_file.h"

namespace seeksim::scenarios {
namespace {

// A drawer view (seeksim generate, drawer_detection frame 9: rendered here, so a change of the scene
// or the renderer may stop it from reproducing) on which PCL's region-boundary tracer walked forever
// before the cloud got its one-pixel border of no returns. Run in a child process so
// that a regression fails in a minute instead of hanging the suite.
TEST(FrameSourceRegressionTest, ARegionAtTheImageBorderDoesNotHang) {
  std::unique_ptr<FrameSource> source = MakeFrameSource(OpenScenario("drawer_detection"));
  const sim::RgbdFrame frame = source->Render(9, DerivedSeed(1, 9)).frame;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const detector::graph::SceneGraph graph = detector::graph::SceneGraph::Build(frame);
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
}  // namespace seeksim::scenarios
