// The bad inputs of README's table, one test each, through the seeksim binary: each exits 1 with one
// line naming the file, field and value (or the cause), quickly, leaving nothing half-written.

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <string>
#include <vector>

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
    // Issue 44: damaged real-frame files.
    const std::string pcd_header =
        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH %W\nHEIGHT %H\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS %P\nDATA %D\n";
    const auto pcd = [&](const std::string& w, const std::string& h, const std::string& p, const std::string& d) {
      return Replace(Replace(Replace(Replace(pcd_header, "%W", w), "%H", h), "%P", p), "%D", d);
    };
    TempFile("bad_input/empty.pcd", "");
    TempFile("bad_input/no_header.pcd", "1 2 3\n4 5 6\n");
    TempFile("bad_input/cut_header.pcd", pcd("4", "4", "16", "binary").substr(0, 50));
    TempFile("bad_input/compressed_zero.pcd", pcd("4", "4", "16", "binary_compressed") + std::string(8, '\0'));
    TempFile("bad_input/negative_width.pcd", pcd("-64", "2", "128", "binary"));
    TempFile("bad_input/huge.pcd", pcd("200000", "200000", "40000000000", "binary"));
    TempFile("bad_input/points_mismatch.pcd", pcd("4", "4", "17", "binary") + std::string(16 * 12, '\0'));
    TempFile("bad_input/words.pcd", pcd("2", "2", "4", "ascii") + "a b c\n1 2 3\n1 2 3\n1 2 3\n");
    TempFile("bad_input/short_rows.pcd", pcd("2", "2", "4", "ascii") + "1 2\n1 2 3\n1 2 3\n1 2 3\n");
    TempFile("bad_input/short_data.pcd", pcd("4", "4", "16", "binary") + std::string(100, '\0'));
    TempFile("bad_input/zmult.xml",
             "<rgb><focal_length_x>50</focal_length_x><focal_length_y>50</focal_length_y><principal_point_x>19.5</principal_point_x>"
             "<principal_point_y>14.5</principal_point_y></rgb><depth><z_multiplication_factor>1e40</z_multiplication_factor></depth>");
    TempFile("bad_input/up_bottom_row.json", "{\"X_BC\": [[1,0,0,0],[0,1,0,0],[0,0,1,1],[0,0,1,1]]}");
    fs::create_directories(t + "/tune_x");
    TempFile("bad_input/tune_x/tune.csv", "max_depth,success_rate,snapshots_mean,error_mm_median,trial_errors,pareto\n3,x,5,2.1,0,1\n");
    {
      std::vector<unsigned char> png;
      cv::imencode(".png", cv::Mat(30, 40, CV_8UC3, cv::Scalar(90, 90, 90)), png);
      TempFile("bad_input/cut_rgb.png", std::string(png.begin(), png.end() - 20));
    }
    write_png("cut_depth", cv::Mat(30, 40, CV_16UC1, cv::Scalar(1500)));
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
    {"CompareUnknownProfile", "compare --scenarios st12_green_box --profiles seeksim,nope", "profile 'nope': scenario 'nope' is neither"},
    {"CompareNotAGreenBoxScenario", "compare --scenarios drawer_detection", "field 'kind' = 'detection' must be 'green_box'"},
    {"CalibrationNoBins", "calibration --scenario st12_green_box --bins 0", "--bins: 0 must be a whole number in [1, 100]"},
    {"RocBadProfileField", "roc --scenario st12_green_box --profiles $T/self_edge.yaml", "profile '$T/self_edge.yaml'"},
    {"TrainCptTooSmall", "train-cpt --width 160 --height 120 --out $T/m", "the box's top face spans"},
    {"FrameMissing", "segment --frame $T/none.pcd", "$T/none.pcd: no such file or folder"},
    {"FrameWithoutIntrinsics", "detect --target box --frame $T/frame_rgb.png", "no intrinsics"},
    {"FrameKNotFourNumbers", "segment --frame $T/frame_rgb.png --K 525,525", "--K '525,525': give four numbers fx,fy,cx,cy"},
    {"FrameOfAnUnknownKind", "segment --frame $T/self_edge.yaml", "unknown frame file type '.yaml'"},
    {"FrameWithASimulatedOption", "detect --target box --frame $T/frame_rgb.png --scene baxter_drawer", "--scene is for a simulated scene"},
    {"SimulatedWithAFrameOption", "detect --scene baxter_drawer --depth-scale 5000", "--depth-scale needs a captured --frame"},
    {"FitNoiseWithoutPlanes", "fit-noise --frame $T/frame_rgb.png --K 50,50,19.5,14.5", "no depth bin holds"},
    // Issue 44.
    {"PcdEmpty", "segment --frame $T/empty.pcd", "$T/empty.pcd: the PCD file is empty"},
    {"PcdWithoutAHeader", "segment --frame $T/no_header.pcd", "$T/no_header.pcd: header line 1: unknown entry '1' (not a PCD file?)"},
    {"PcdHeaderCutShort", "segment --frame $T/cut_header.pcd", "the PCD header ends before its DATA line (the file is cut short)"},
    {"PcdCompressedSizesZero", "segment --frame $T/compressed_zero.pcd", "the compressed data unpacks to 0 bytes; the header's 16 points of 12 bytes need 192"},
    {"PcdNegativeWidth", "segment --frame $T/negative_width.pcd", "field 'WIDTH' = -64 must be a whole number in [0, 67108864]"},
    {"PcdTooManyPoints", "segment --frame $T/huge.pcd", "field 'POINTS' = 40000000000 must be a whole number in [0, 67108864]"},
    {"PcdPointsNotWidthTimesHeight", "segment --frame $T/points_mismatch.pcd", "field 'POINTS' = 17 but WIDTH x HEIGHT = 4 x 4 = 16"},
    {"PcdRowsOfWords", "segment --frame $T/words.pcd", "data row 1: 'a' is not a number"},
    {"PcdShortRows", "segment --frame $T/short_rows.pcd", "data row 1 has 2 values; the header's FIELDS and COUNT need 3"},
    {"PcdDataCutShort", "segment --frame $T/short_data.pcd", "need 192 bytes of data, the file holds 100 (cut short?)"},
    {"DepthScaleTiny", "segment --frame $T/frame_rgb.png --K 50,50,19.5,14.5 --depth-scale 1e-40", "--depth-scale: a depth scale of 1e-40 depth units per metre is outside [10, 100000]"},
    {"DepthScaleOfKilometres", "fit-noise --frame $T/frame_rgb.png --K 50,50,19.5,14.5 --depth-scale 1e-3", "a depth scale of 0.001 depth units per metre is outside [10, 100000]"},
    {"DepthScaleZero", "segment --frame $T/frame_rgb.png --K 50,50,19.5,14.5 --depth-scale 0", "--depth-scale: 0 must be a number > 0"},
    {"DepthOfAThousandKilometres", "segment --frame $T/frame_rgb.png --K 50,50,19.5,14.5 --depth-scale 10",
     "the median depth is 150 m, beyond any RGB-D sensor's 50 m; is the depth scale right?"},
    {"IntrinsicsZMultiplicationHuge", "segment --frame $T/frame_rgb.png --intrinsics $T/zmult.xml",
     "zmult.xml: field 'z_multiplication_factor' = 1e+40 m per unit: a depth scale of 1e-40 depth units per metre"},
    {"FocalLengthHuge", "segment --frame $T/frame_rgb.png --K 1e300,50,19.5,14.5", "fx = 1e+300 is beyond 100000 px"},
    {"UpPoseBottomRow", "segment --frame $T/frame_rgb.png --K 50,50,19.5,14.5 --up $T/up_bottom_row.json",
     "up_bottom_row.json: field 'X_BC' row 4 is [0, 0, 1, 1]; a rigid transform's is [0, 0, 0, 1]"},
    {"WidthNotWhole", "render --scene baxter_drawer --width 32.5 --out $T/o", "--width: 32.5 must be a whole number in [1, 100000]"},
    {"RangeBoundsReadable", "check-bop $T/dir --depth-tolerance-mm -1", "must be a number in [0, 1000]"},
    {"PngCutShort", "segment --frame $T/cut_rgb.png --depth $T/cut_depth.png --K 50,50,19.5,14.5", "$T/cut_rgb.png: the PNG's chunk 'IDAT' claims"},
    {"TuneCsvWithAWord", "report $T/tune_x", "tune.csv: line 2: column 'success_rate' = 'x' is not a number"},
    {"ScenarioNoisePresetUnknownField", "run $T/noisy.yaml --trials 1", "noisy.yaml: field 'sensor_noise': $T/typo_noise.yaml: unknown field 'sigma'"},
};

INSTANTIATE_TEST_SUITE_P(Cli, BadInputTest, ::testing::ValuesIn(kBadInputs),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace seeksim::scenarios
