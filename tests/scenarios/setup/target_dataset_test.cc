#include "scenarios/setup/target_dataset.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "detector/graph/target_detector.h"
#include "tests/support/error_of.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::scenarios {
namespace {

using ::testing::HasSubstr;

std::string TempFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// The placed instance's surfaces are the target's; frames without it have none. The frames are
// noiseless: what is checked is the labelling, and at 320x240 the sensor noise can keep a box's
// top (some 200 points of the segmented grid) from being segmented at all.
TEST(TargetDatasetTest, ATargetSceneFilePlacesOneInstancePerFrame) {
  TargetDatasetOptions o;
  o.target = "box";
  o.targets = 3;
  o.backgrounds = 2;
  o.width = 320;
  o.height = 240;
  o.noise = sim::SensorNoiseOptions::Perfect();
  std::ostringstream log;
  const std::vector<LabelledGraph> frames = GenerateTargetFrames(o, log);
  ASSERT_EQ(frames.size(), 5u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(frames[i].truth.present);
    EXPECT_THAT(frames[i].truth.object.instance, ::testing::AnyOf("drawer_room_clutter_0", "drawer_room_clutter_2"));
    EXPECT_FALSE(frames[i].truth.target_nodes.empty()) << "frame " << i;
  }
  for (int i = 3; i < 5; ++i) {
    EXPECT_FALSE(frames[i].truth.present);
    EXPECT_TRUE(frames[i].truth.target_nodes.empty()) << "frame " << i;
  }
}

// A template that seeksim does not ship, read from its file alone, detects the placed box: no code of
// its own, the generic description (its surfaces) and the scene of the box target.
TEST(TargetDatasetTest, ANewTemplateFileAloneGivesAWorkingDetector) {
  const std::string path = TempFile("box_top_only.yaml", R"yaml(
target: box_top
nodes:
  top:
    constraints:
      - {type: orientation, direction: up, max_angle_deg: 20}
      - {type: size, length: [0.1, 0.5], width: [0.08, 0.4]}
      - {type: rectangle, min_fill: 0.85, min_rectangularity: 0.75, occluder_distance: 0.01}
templates:
  - {name: top, nodes: [top]}
)yaml");
  const detector::graph::TargetDetector detector = detector::graph::TargetDetector::Load(path);
  TargetDatasetOptions o;
  o.target = "box";
  o.seed = 3;
  o.targets = 6;
  o.backgrounds = 0;
  std::ostringstream log;
  int found = 0;
  for (const LabelledGraph& f : GenerateTargetFrames(o, log)) {
    const detector::graph::GraphDetections d = detector.Detect(f.graph);
    for (const std::vector<int>& object : d.objects) {
      const bool on_target = std::all_of(object.begin(), object.end(), [&](int n) {
        return std::count(f.truth.target_nodes.begin(), f.truth.target_nodes.end(), n) > 0;
      });
      if (on_target) {
        ++found;
        break;
      }
    }
  }
  EXPECT_GE(found, 4) << "the box's top found in " << found << " of 6 frames";
}

TEST(TargetDatasetTest, BadTargetSceneFilesNameTheFileAndField) {
  using testing::ErrorOf;
  EXPECT_THAT(ErrorOf([] { TargetScene scene("no_such_target"); }), HasSubstr("has no scene to draw frames from"));
  const std::string no_instances = TempFile("no_instances.yaml", "target: x\nscene: baxter_drawer\ninstances: []\n"
                                                                 "place: {x: [1, 1.2], y: [0, 0.1], yaw_deg: [0, 10]}\n");
  EXPECT_THAT(ErrorOf([&] { LoadTargetSceneFile(no_instances); }),
              AllOf(HasSubstr("no_instances.yaml"), HasSubstr("'instances' must name at least one body")));
  const std::string bad_yaw = TempFile("bad_yaw.yaml", "target: x\nscene: baxter_drawer\ninstances: [a]\n"
                                                       "place: {x: [1, 1.2], y: [0, 0.1], yaw_deg: [0, 270]}\n");
  EXPECT_THAT(ErrorOf([&] { LoadTargetSceneFile(bad_yaw); }), AllOf(HasSubstr("bad_yaw.yaml: place"), HasSubstr("yaw_deg")));
  const std::string typo = TempFile("typo.yaml", "target: x\nscene: baxter_drawer\ninstance: [a]\n");
  EXPECT_THAT(ErrorOf([&] { LoadTargetSceneFile(typo); }), HasSubstr("instance"));
}

}  // namespace
}  // namespace seeksim::scenarios
