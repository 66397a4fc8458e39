// The seeksim binary end to end: bad input gets one clear line on stderr and
// a non-zero exit; good input writes what it says it writes.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sys/wait.h>

#include "tests/support/cli_run.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::scenarios {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using testing::CliRun;
using testing::Seeksim;
using testing::TempFile;

const std::string kBareScene =
    testing::SceneXml(R"(<camera name="down" pos="0 0 1" fovy="45"/>
                         <geom name="box" type="box" pos="0 0 0.1" size="0.1 0.1 0.1"/>)");

TEST(CliTest, MissingMjcfIsNamed) {
  const CliRun r = Seeksim("render --scene /no/such/scene.xml --camera down --out " + ::testing::TempDir() + "/x");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("seeksim: error: scene '/no/such/scene.xml' is neither a shipped scene"));
}

TEST(CliTest, MalformedXmlNamesTheFile) {
  const std::string path = TempFile("cli_malformed.xml", "<mujoco><worldbody><geom></mujoco>");
  const CliRun r = Seeksim("render --scene " + path + " --camera down --out " + ::testing::TempDir() + "/x");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("cannot load MJCF '" + path + "'"));
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "not one line: " << r.output;
}

TEST(CliTest, UnknownCameraIsNamed) {
  const std::string path = TempFile("cli_scene.xml", kBareScene);
  const CliRun r = Seeksim("render --scene " + path + " --camera wrist --out " + ::testing::TempDir() + "/x");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("unknown camera 'wrist'"));
}

TEST(CliTest, BareFileNeedsACamera) {
  const std::string path = TempFile("cli_scene.xml", kBareScene);
  const CliRun r = Seeksim("render --scene " + path + " --out " + ::testing::TempDir() + "/x");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("--camera"));
}

TEST(CliTest, OversizeResolutionIsAClearError) {
  const std::string path = TempFile("cli_scene.xml", kBareScene);
  const std::string out = ::testing::TempDir() + "/cli_oversize";
  fs::remove_all(out);
  const CliRun r = Seeksim("render --scene " + path + " --camera down --width 1920 --height 1080 --out " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("1920x1080 exceeds the offscreen buffer 1280x960"));
  EXPECT_FALSE(fs::exists(out + "/rgb.png"));  // nothing half-written
}

TEST(CliTest, UnknownNoiseModelIsRejected) {
  const std::string path = TempFile("cli_scene.xml", kBareScene);
  const CliRun r = Seeksim("render --scene " + path + " --camera down --noise kinect --out " + ::testing::TempDir());
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.output, HasSubstr("kinect"));
}

TEST(CliTest, RenderWritesTheFiveFilesWithTheSeed) {
  const std::string path = TempFile("cli_scene.xml", kBareScene);
  const std::string out = ::testing::TempDir() + "/cli_render";
  fs::remove_all(out);
  const CliRun r = Seeksim("render --scene " + path + " --camera down --width 320 --height 240 --seed 9 "
                        "--noise xtion --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"rgb.png", "depth.png", "labels.png", "cloud.pcd", "camera.json", "objects.json"}) {
    EXPECT_TRUE(fs::is_regular_file(out + "/" + f)) << f;
    EXPECT_THAT(r.output, HasSubstr(out + "/" + f));
  }
  std::ifstream in(out + "/camera.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["seed"], 9);
  EXPECT_EQ(j["noise"], "xtion");
  EXPECT_EQ(j["width"], 320);
  std::ifstream gt_in(out + "/objects.json");
  const nlohmann::json gt = nlohmann::json::parse(gt_in);
  EXPECT_EQ(gt["seed"], 9);
  ASSERT_EQ(gt["objects"].size(), 0u);  // the bare scene's box is a world geom, not a body
}

// EGL (a GPU where there is one, Mesa's software device elsewhere) and OSMesa
// draw the same scene to the same depth, within a millimetre.
TEST(CliTest, EglAndOsmesaRenderTheSameDepth) {
  const std::string path = TempFile("cli_scene.xml", kBareScene);
  const std::string out = ::testing::TempDir() + "/cli_gl_";
  const CliRun osmesa = Seeksim("render --scene " + path + " --camera down --out " + out + "osmesa");
  ASSERT_EQ(osmesa.status, 0) << osmesa.output;
  EXPECT_THAT(osmesa.output, HasSubstr("osmesa: "));
  const CliRun egl = Seeksim("render --scene " + path + " --camera down --out " + out + "egl", "SEEKSIM_GL=egl");
  ASSERT_EQ(egl.status, 0) << egl.output;
  EXPECT_THAT(egl.output, HasSubstr("egl: "));
  const cv::Mat a = cv::imread(out + "osmesa/depth.png", cv::IMREAD_UNCHANGED);
  const cv::Mat b = cv::imread(out + "egl/depth.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_LE(cv::norm(a, b, cv::NORM_INF), 1.0);
}

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Same scene, same seed: byte-identical images, cloud and metadata; another
// seed gives another noisy depth.
TEST(CliTest, SameSeedRendersIdenticalFilesTwice) {
  const std::string out = ::testing::TempDir() + "/cli_determinism_";
  for (const char* run : {"a", "b", "c"}) {
    const std::string seed = std::string(run) == "c" ? "8" : "7";
    const CliRun r = Seeksim("render --scene baxter_drawer --width 320 --height 240 --noise xtion --seed " +
                             seed + " --out " + out + run);
    ASSERT_EQ(r.status, 0) << r.output;
  }
  for (const char* f : {"rgb.png", "depth.png", "labels.png", "cloud.pcd", "camera.json"}) {
    const std::string a = ReadBytes(out + "a/" + f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, ReadBytes(out + "b/" + f)) << f;
  }
  EXPECT_NE(ReadBytes(out + "a/depth.png"), ReadBytes(out + "c/depth.png"));
  EXPECT_EQ(ReadBytes(out + "a/labels.png"), ReadBytes(out + "c/labels.png"));  // labels are truth
}

TEST(CliTest, UnknownGlBackendIsOneClearLine) {
  const std::string path = TempFile("cli_scene.xml", kBareScene);
  const CliRun r = Seeksim("render --scene " + path + " --camera down --out " + ::testing::TempDir() + "/x",
                           "SEEKSIM_GL=vulkan");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("seeksim: error: SEEKSIM_GL='vulkan' is not a GL backend"));
}

TEST(CliTest, RunWithoutATrainedModelSaysWhatToDo) {
  const CliRun r = Seeksim("run st12_green_box --trials 1 --model /no/such/model");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("no detector model '/no/such/model/model.json' (run seeksim train-cpt first)"));
}

TEST(CliTest, MalformedModelNamesTheFileAndField) {
  const std::string dir = ::testing::TempDir() + "/cli_bad_model";
  fs::create_directories(dir);
  TempFile("cli_bad_model/model.json", R"({"schema_version": 4, "seed": 1, "box": {"length": 0.12, "width": 0.08, "height": 0.05}})");
  const CliRun r = Seeksim("run st12_green_box --trials 1 --model " + dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr(dir + "/model.json: field 'colour' is missing"));
  TempFile("cli_bad_model/model.json", "{not json");
  const CliRun r2 = Seeksim("run st12_green_box --trials 1 --model " + dir);
  EXPECT_EQ(r2.status, 1);
  EXPECT_THAT(r2.output, HasSubstr("model.json: not valid JSON"));
}

TEST(CliTest, RunRejectsUnknownScenarioAndPolicy) {
  EXPECT_NE(Seeksim("run kitchen --trials 1").status, 0);
  const CliRun r = Seeksim("run st12_green_box --policy spiral");
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.output, HasSubstr("spiral"));
}

TEST(CliTest, TheSearchSemanticsFlagsAndRocRejectBadValues) {
  CliRun r = Seeksim("run st12_green_box --trials 1 --initial-split 2by3");
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.output, HasSubstr("--initial-split = '2by3' must be ROWSxCOLS"));
  r = Seeksim("run st12_green_box --trials 1 --reject everything");
  EXPECT_THAT(r.output, HasSubstr("--reject = 'everything' must be region or search"));
  r = Seeksim("run st12_green_box --trials 1 --sensor lidar");
  EXPECT_THAT(r.output, HasSubstr("--sensor = 'lidar' must be colour or rgbd"));
  r = Seeksim("run drawer_detection --trials 1 --region-prior fixed");
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.output, HasSubstr("--region-prior does not apply to drawer_detection"));
  r = Seeksim("roc --max-prob 0.9,1.5 --trials 2 --model /no/model --out " + ::testing::TempDir() + "/cli_roc");
  EXPECT_NE(r.status, 0);
  r = Seeksim("bench search --scenario drawer_detection --trials 1");
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.output, HasSubstr("green_box"));
}

TEST(CliTest, Table3WritesTheIssuesKeys) {
  const std::string json = ::testing::TempDir() + "/cli_table3.json";
  fs::remove(json);
  const CliRun r = Seeksim("table3 --train 2 --test 2 --backgrounds 2 --random-orders 3 --json " + json);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("Algorithm 2"));
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key : {"random_ms", "sampling_ms", "greedy_ms", "optimal_ms", "greedy_runs", "sampling_runs",
                          "precision", "recall", "detect_ms_random", "detect_ms_greedy", "graph_ms"}) {
    EXPECT_TRUE(j["handle_box"].contains(key)) << key;
    EXPECT_TRUE(j["pointing_hand"].contains(key)) << key;
  }
  EXPECT_EQ(j["handle_box"]["greedy_runs"], 28);  // 7 + 6 + ... + 1 replays for 7 constraints
  EXPECT_EQ(j["pointing_hand"]["greedy_runs"], 21);  // 6 + 5 + ... + 1
  EXPECT_EQ(j["handle_box"]["sampling_runs"], 300);
  // The whole frame's detection includes the segmentation and the graph's own work.
  for (const char* target : {"handle_box", "pointing_hand"}) {
    EXPECT_GT(j[target]["detect_ms_greedy"].get<double>(), j[target]["segment_ms"].get<double>()) << target;
    EXPECT_GT(j[target]["detect_ms_random"].get<double>(), j[target]["segment_ms"].get<double>()) << target;
  }
}

// Every shipped template runs through table3 with no code of its own: the box and the microwave are
// drawn from their target scene files (models/targets/) and described by their surfaces.
TEST(CliTest, Table3RunsEveryShippedTemplate) {
  const std::string json = ::testing::TempDir() + "/cli_table3_any.json";
  fs::remove(json);
  const CliRun r = Seeksim("table3 --target box --target microwave --train 3 --test 3 --backgrounds 2 --random-orders 2 "
                           "--json " + json);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("box: no optimal order (13 constraints; at most 9 are enumerated)"));
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["box"]["optimal_ms"].is_null());  // not enumerable: no number rather than a made-up one
  EXPECT_EQ(j["box"]["greedy_runs"], 91);         // 13 + 12 + ... + 1
  EXPECT_EQ(j["microwave"]["optimal_runs"], 24);  // 4! orders
  for (const char* target : {"box", "microwave"}) {
    EXPECT_GT(j[target]["greedy_ms"].get<double>(), 0) << target;
    EXPECT_GT(j[target]["recall"].get<double>(), 0) << target;  // found in some of the 3 test frames
  }
}

TEST(CliTest, BenchDetectLoadsALearnedOrderAndNamesABadOne) {
  const std::string dir = ::testing::TempDir() + "/cli_orders";
  ASSERT_EQ(Seeksim("table3 --target handle_drawer --train 2 --test 1 --backgrounds 2 --random-orders 2 "
                    "--orders-out " + dir).status, 0);
  const CliRun r = Seeksim("bench detect --frames 1 --order " + dir + "/handle_drawer_greedy.json");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("found in 1"));
  const std::string bad = TempFile("cli_bad_order.json", R"json({"target": "handle_drawer", "order": ["size(top)"]})json");
  const CliRun b = Seeksim("bench detect --frames 1 --order " + bad);
  EXPECT_EQ(b.status, 1);
  EXPECT_THAT(b.output, HasSubstr("must name each of the 7 constraints once"));
}

TEST(CliTest, BenchDetectWritesDetectAndSegmentTimes) {
  const std::string json = ::testing::TempDir() + "/cli_bench_detect.json";
  const CliRun r = Seeksim("bench detect --frames 1 --json " + json);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_GT(j["detect_ms"].get<double>(), j["segment_ms"].get<double>() * 0.5);
  EXPECT_GT(j["segment_ms"].get<double>(), 0.0);
}

// bench segment on simulated views only (an empty --real folder): both backends timed on the same
// frames, the JSON under the issue's keys; a --real folder that does not exist is refused.
TEST(CliTest, BenchSegmentTimesTheCellsBackendBesidePcls) {
  const std::string json = ::testing::TempDir() + "/cli_bench_segment.json", empty = ::testing::TempDir() + "/cli_no_real_frames";
  fs::create_directories(empty);
  const CliRun r = Seeksim("bench segment --frames 1 --repeats 1 --real " + empty + " --json " + json);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("handle_drawer view 0"));
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["frames"].size(), 2u);  // one view of each Table III target
  for (const char* key : {"cells_ms_median", "pcl_ms_median", "ratio", "plane_iou_median", "coverage_min"}) {
    EXPECT_GT(j[key].get<double>(), 0.0) << key;
  }
  EXPECT_TRUE(j["table_iou_min"].is_null());  // no labelled frame
  const CliRun bad = Seeksim("bench segment --frames 1 --real " + empty + "/absent");
  EXPECT_EQ(bad.status, 1);
  EXPECT_THAT(bad.output, HasSubstr("no such folder"));
  // segment --backend chooses it for one frame; an unknown backend is refused.
  const std::string frame = ::testing::TempDir() + "/cli_segment_frame";
  ASSERT_EQ(Seeksim("render --scene baxter_drawer --noise xtion --out " + frame).status, 0);
  const CliRun cells = Seeksim("segment --frame " + frame + " --backend cells --json " + frame + "/cells.json");
  ASSERT_EQ(cells.status, 0) << cells.output;
  std::ifstream cells_in(frame + "/cells.json");
  EXPECT_GT(nlohmann::json::parse(cells_in)["planes"].get<int>(), 2);
  const CliRun unknown = Seeksim("segment --frame " + frame + " --backend cape");
  EXPECT_EQ(unknown.status, 1);
  EXPECT_THAT(unknown.output, HasSubstr("--backend"));
}

TEST(CliTest, DetectFindsThePointingHandAndWritesTheOverlay) {
  const std::string dir = ::testing::TempDir() + "/cli_detect";
  fs::remove_all(dir);
  const CliRun r = Seeksim("detect --scene baxter_pointing --out " + dir + " --json " + dir + "/copy.json");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("pointing hand: arm"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/overlay.png"));
  std::ifstream in(dir + "/detections.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["detections"].size(), 1u);
  EXPECT_EQ(j["detections"][0]["fingertip_B"].size(), 3u);
  EXPECT_EQ(j["seed"], 1);
  const CliRun bad = Seeksim("detect --scene st12_green_box");
  EXPECT_EQ(bad.status, 1);
  EXPECT_THAT(bad.output, HasSubstr("has no graph target; give --target"));
}

TEST(CliTest, BenchRenderWritesItsFiguresAsJson) {
  const std::string json = ::testing::TempDir() + "/cli_bench.json";
  fs::remove(json);
  const CliRun r = Seeksim("bench render --scene st12_green_box --frames 2 --width 160 --height 120 --json " + json);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("full/bare"));
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_GT(j["ratio"].get<double>(), 0.0);
  ASSERT_EQ(j["scenes"].size(), 1u);
  EXPECT_GT(j["scenes"][0]["bare_ms"].get<double>(), 0.0);
  EXPECT_GT(j["scenes"][0]["physics_realtime_factor"].get<double>(), 0.0);
  EXPECT_TRUE(j.contains("git_revision"));
}

TEST(CliTest, InteractPrintsTheTransitionsAndWritesTheIssueKeys) {
  const std::string json = ::testing::TempDir() + "/cli_interact.json";
  fs::remove(json);
  const CliRun r = Seeksim("interact --scenario pointing_away --no-frames --no-video --json " + json);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("1 -> 2 (selected)"));
  EXPECT_THAT(r.output, HasSubstr("scenario expects: no command -> PASS"));
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["command"].is_null());
  EXPECT_TRUE(j["expected_time_s"].is_null());
  EXPECT_EQ(j["states"], nlohmann::json::array({1, 2, 1}));
  EXPECT_GT(j["fps"].get<double>(), 0.0);
  EXPECT_TRUE(j.contains("command_time_s"));
  EXPECT_EQ(j["seed"], 7);
}

TEST(CliTest, InteractAndItsBenchmarkRejectBadScenariosWithOneLine) {
  CliRun r = Seeksim("interact --scenario no_such_scenario");
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.output, HasSubstr("'no_such_scenario' is neither a file nor a shipped scenario"));
  const std::string bad = ::testing::TempDir() + "/bad_interaction.yaml";
  std::ofstream(bad) << "kind: interaction\nframe_rate_hz: 500\n";
  r = Seeksim("bench interact --scenario " + bad);
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.output, HasSubstr(bad + ": field 'frame_rate_hz' = 500 is outside [1, 120]"));
}

TEST(CliTest, BenchInteractPrintsTheRateBesideTheRenderRate) {
  // A short copy of the shipped session keeps the test quick.
  std::ifstream shipped(std::string(SEEKSIM_SCENARIOS_DIR) + "/pointing_heat_mug.yaml");
  std::stringstream text;
  text << shipped.rdbuf();
  std::string yaml = text.str();
  yaml.replace(yaml.find("duration_s: 9"), 13, "duration_s: 1");
  const std::string path = ::testing::TempDir() + "/short_session.yaml", json = ::testing::TempDir() + "/cli_bench_interact.json";
  std::ofstream(path) << yaml;
  const CliRun r = Seeksim("bench interact --scenario " + path + " --json " + json);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("bare render (baseline)"));
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key : {"loop_fps", "fps", "render_fps", "ratio", "goal_met"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["frames"], 16);
}

TEST(CliTest, RobustnessSweepsAFaultOverDrawerDetectionAndPlotsIt) {
  const std::string dir = ::testing::TempDir() + "/cli_robustness";
  fs::remove_all(dir);
  const CliRun r = Seeksim("robustness --scenario drawer_detection --fault depth_dropout=0,1 --fault detector_exception=0:1:0.5 "
                           "--trials 3 --out " + dir + " --json " + dir + "/robustness.json");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("depth_dropout"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/robustness.png"));
  const auto j = nlohmann::json::parse(std::ifstream(dir + "/robustness.json"));
  EXPECT_EQ(j["kind"], "detection");
  ASSERT_EQ(j["faults"].size(), 2u);
  const auto& dropout = j["faults"][0]["levels"];
  ASSERT_EQ(dropout.size(), 2u);
  // All depth gone: no surface, no drawer, and no crash.
  EXPECT_EQ(dropout[1]["success_rate"], 0.0);
  const auto& thrown = j["faults"][1]["levels"];
  ASSERT_EQ(thrown.size(), 3u);
  EXPECT_EQ(thrown[0]["lost_views"], 0);
  // The detector throws on every view: every trial loses its 3 views and misses the drawer; an
  // injected fault is never a trial's error.
  EXPECT_EQ(thrown[2]["trial_errors"], 0);
  EXPECT_EQ(thrown[2]["lost_views"], 9);
  EXPECT_EQ(thrown[2]["success_rate"], 0.0);
  for (const char* key : {"level", "success_rate", "snapshots_mean", "error_mm_median", "trial_errors", "lost_views"}) {
    EXPECT_TRUE(thrown[0].contains(key)) << key;
  }
}

TEST(CliTest, RobustnessAndGenerateRejectBadArguments) {
  CliRun r = Seeksim("robustness --scenario drawer_detection --fault smoke=1");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("unknown fault 'smoke'"));
  r = Seeksim("robustness --scenario drawer_detection --fault luminosity=1,0.01");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("fault 'luminosity' = 0.01"));
  r = Seeksim("robustness --scenario drawer_detection --fault depth_dropout=0:x");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("'x' is not a number"));
  r = Seeksim("robustness --scenario pointing_heat_mug --fault depth_dropout=0");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("not kind 'interaction'"));
  r = Seeksim("generate --scenario st12_green_box --frames 2 --out " + ::testing::TempDir() + "/cli_gen --shard 3/2");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("--shard '3/2' must be I/N"));
  r = Seeksim("generate --scenario pointing_heat_mug --frames 2 --out " + ::testing::TempDir() + "/cli_gen2");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("not kind 'interaction'"));
  r = Seeksim("merge --out " + ::testing::TempDir() + "/cli_merge /no/such/shard");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("is not a complete dataset"));
}

TEST(CliTest, RunDispatchesADetectionScenario) {
  const std::string json = ::testing::TempDir() + "/cli_run_detection.json";
  const CliRun r = Seeksim("run drawer_detection --trials 2 --width 320 --height 240 --json " + json);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("drawer_detection: 2 trials"));
  const auto j = nlohmann::json::parse(std::ifstream(json));
  EXPECT_EQ(j["trials"], 2);
  EXPECT_EQ(j["scenario"], "drawer_detection");
  EXPECT_TRUE(j.contains("success_rate"));
}

TEST(CliTest, RunRefusesAFlagTheScenarioKindHasNoUseFor) {
  for (const char* flag : {"--policy lawnmower", "--max-depth 3", "--model out/none", "--pose-error-mm 2"}) {
    const CliRun r = Seeksim(std::string("run drawer_detection --trials 1 ") + flag);
    EXPECT_EQ(r.status, 1) << flag;
    EXPECT_THAT(r.output, HasSubstr("does not apply to drawer_detection (kind detection:")) << r.output;
  }
  const CliRun r = Seeksim("run pointing_heat_mug --absent-rate 0.5");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("--absent-rate does not apply to pointing_heat_mug (kind interaction:")) << r.output;
}

TEST(CliTest, AMissingRenderingBackEndIsOneClearMessageAndWritesNothing) {
  // Files that are not libraries, found first on the library path, stand for a missing OSMesa / EGL.
  const std::string fake = ::testing::TempDir() + "/cli_no_gl";
  fs::create_directories(fake);
  for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so", "libEGL.so.1", "libEGL.so"}) {
    std::ofstream(fake + "/" + name) << "not a library";
  }
  const std::string out = ::testing::TempDir() + "/cli_no_gl_out";
  fs::remove_all(out);
  CliRun r = Seeksim("render --scene st12_green_box --out " + out, "LD_LIBRARY_PATH=" + fake);
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("seeksim: error: cannot open OSMesa (Debian package libosmesa6)"));
  r = Seeksim("render --scene st12_green_box --out " + out, "LD_LIBRARY_PATH=" + fake + " SEEKSIM_GL=egl");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("seeksim: error: cannot open EGL (Debian package libegl1)"));
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace seeksim::scenarios
