// The bad inputs of README's table, one test each, through the seeksim binary: each exits 1 with one
// line naming the file, field and value (or the cause), quickly, leaving nothing half-written.

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <string>

#include "tests/support/cli_run.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::scenarios {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::Seeksim;
using testing::TempFile;

struct BadInput {
  const char* name;      // the test's name
  const char* args;      // the command line; $T is a scratch directory
  const char* expected;  // a part of the one-line error
};

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {
 protected:
  static void SetUpTestSuite() {
    const std::string t = ::testing::TempDir() + "/bad_input";
    fs::create_directories(t + "/dir");
    TempFile("bad_input/nan_camera.xml", "<mujoco><worldbody><camera name='down' pos='0 nan 1'/>"
                                         "<geom type='plane' size='1 1 0.1'/></worldbody></mujoco>");
    TempFile("bad_input/seed_too_big.yaml", "kind: detection\ntarget: handle_drawer\nseed: 3000000000\n");
    TempFile("bad_input/interaction_without_hand.yaml",
             "kind: interaction\nscene: st12_green_box\nobjects: {static: [floor], tabletop: [green_box]}\ntable: floor\n"
             "hand: {keyframes: [{t: 0, wrist: [1, 0, 0.5], point_at: [0.5, 0, 0]}]}\n");
    // A 40x30 frame pair, a plane 1.5 m away: too small for any large plane.
    // Written beside and renamed, as TempFile does: another test's process may be reading them.
    const auto write_png = [&](const std::string& name, const cv::Mat& image) {
      const std::string tmp = t + "/" + name + "." + std::to_string(getpid()) + ".png";
      cv::imwrite(tmp, image);
      fs::rename(tmp, t + "/" + name + ".png");
    };
    write_png("frame_rgb", cv::Mat(30, 40, CV_8UC3, cv::Scalar(90, 90, 90)));
    write_png("frame_depth", cv::Mat(30, 40, CV_16UC1, cv::Scalar(1500)));
    TempFile("bad_input/typo_noise.yaml", "sigma: 0.002\n");
    TempFile("bad_input/noisy.yaml", "kind: detection\ntarget: handle_drawer\nsensor_noise: typo_noise.yaml\n");
    TempFile("bad_input/self_edge.yaml",
             "target: x\nnodes:\n  a: {constraints: [{type: size, length: [0.1, 1], width: [0.1, 1]}]}\n"
             "templates: [{nodes: [a], edges: [[a, a]]}]\n");
  }
};

TEST_P(BadInputTest, ExitsOneWithOneLineNamingTheCause) {
  const std::string t = ::testing::TempDir() + "/bad_input";
  const testing::CliRun r = Seeksim(Replace(GetParam().args, "$T", t));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr(Replace(GetParam().expected, "$T", t)));
  // One line: the error, nothing else (no MuJoCo warning on stdout, no progress); CLI11's usage errors
  // add their "Run with --help" line.
  const std::string hint = "Run with --help for more information.\n";
  const int lines = static_cast<int>(std::count(r.output.begin(), r.output.end(), '\n')) - (r.output.ends_with(hint) ? 1 : 0);
  EXPECT_EQ(lines, 1) << r.output;
  EXPECT_FALSE(fs::exists("MUJOCO_LOG.TXT"));
}

const BadInput kBadInputs[] = {
    {"TemplateFromADevice", "detect --scene baxter_drawer --target /dev/zero --out $T/o",
     "template file '/dev/zero' is not a regular file"},
    {"OrderFromADevice", "detect --scene baxter_drawer --order /dev/zero --out $T/o", "order file '/dev/zero' is not a regular file"},
    {"OrderIsADirectory", "detect --scene baxter_drawer --order $T/dir --out $T/o", "order file '$T/dir' is a directory"},
    {"TemplatePathMissing", "detect --scene baxter_drawer --target /no/such.yaml --out $T/o",
     "template file '/no/such.yaml': no such file"},
    {"TemplateNameUnknown", "detect --scene baxter_drawer --target drawer --out $T/o", "unknown target 'drawer' (shipped: "},
    {"TemplateSelfEdge", "detect --scene baxter_drawer --target $T/self_edge.yaml --out $T/o",
     "templates[0]: field 'edges[0]' = [a, a] joins a node to itself"},
    {"NegativeSeed", "render --scene baxter_drawer --seed -1 --out $T/o", "--seed = -1 must be a whole number in [0, 18446744073709551615]"},
    {"SeedAboveTwoToThe64", "render --scene baxter_drawer --seed 18446744073709551616 --out $T/o",
     "--seed = 18446744073709551616 must be a whole number"},
    {"GenerateNegativeSeed", "generate --scenario drawer_detection --frames 2 --seed -5 --out $T/g", "--seed = -5 must be"},
    {"GenerateBadSplit", "generate --scenario drawer_detection --frames 2 --split Train! --out $T/g",
     "--split: split 'Train!' must be 1-32 lower-case letters, digits or '_'"},
    {"CheckBopNotADataset", "check-bop $T/dir", "'$T/dir' is not a complete seeksim dataset (no dataset.json)"},
    {"NanPoseError", "run st12_green_box --pose-error-deg nan", "--pose-error-deg = 'nan' is not a number"},
    {"UnknownVerb", "frobnicate", "unknown verb 'frobnicate'"},
    {"NanInMjcfCamera", "render --scene $T/nan_camera.xml --camera down --out $T/o", "MuJoCo warning in loading MJCF '$T/nan_camera.xml': XML contains a 'NaN'"},
    {"MjcfFromADevice", "render --scene /dev/zero --out $T/o", "scene '/dev/zero' is neither a shipped scene"},
    {"ScenarioSeedBoundExact", "run $T/seed_too_big.yaml --trials 1", "field 'seed' = 3000000000 is outside [0, 2147483647]"},
    {"InteractionSceneWithoutHand", "interact --scenario $T/interaction_without_hand.yaml --out $T/i",
     "has no pointing hand (no body 'hand_arm')"},
    {"JsonOptionIsADirectory", "detect --scene baxter_drawer --json $T/dir --out $T/o", "--json $T/dir is a directory"},
    {"TuneOneParameterTwice", "tune --scenario drawer_detection --trials 1 --param front.size.width[0]=0.1,0.2 --param front.size.width[0]=0.15",
     "are the same parameter; give it once"},
    {"TuneOnlyNegativeThresholds", "tune --scenario drawer_detection --trials 1 --param front.size.width[0]=-0.2,-0.1",
     "no valid point in the grid"},
    {"TrainCptTooSmall", "train-cpt --width 160 --height 120 --out $T/m", "the box's top face spans"},
    {"FrameMissing", "segment --frame $T/none.pcd", "$T/none.pcd: no such file or folder"},
    {"FrameWithoutIntrinsics", "detect --target box --frame $T/frame_rgb.png", "no intrinsics"},
    {"FrameKNotFourNumbers", "segment --frame $T/frame_rgb.png --K 525,525", "--K '525,525': give four numbers fx,fy,cx,cy"},
    {"FrameOfAnUnknownKind", "segment --frame $T/self_edge.yaml", "unknown frame file type '.yaml'"},
    {"FrameWithASimulatedOption", "detect --target box --frame $T/frame_rgb.png --scene baxter_drawer", "--scene is for a simulated scene"},
    {"SimulatedWithAFrameOption", "detect --scene baxter_drawer --depth-scale 5000", "--depth-scale needs a captured --frame"},
    {"FitNoiseWithoutPlanes", "fit-noise --frame $T/frame_rgb.png --K 50,50,19.5,14.5", "no depth bin holds"},
    {"ScenarioNoisePresetUnknownField", "run $T/noisy.yaml --trials 1", "noisy.yaml: field 'sensor_noise': $T/typo_noise.yaml: unknown field 'sigma'"},
};

INSTANTIATE_TEST_SUITE_P(Cli, BadInputTest, ::testing::ValuesIn(kBadInputs),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace seeksim::scenarios
