// seeksim generate / merge: the BOP layout, shards that merge byte for byte into
// the single-process dataset, local workers, resume, and SIGKILL at random
// points (a rerun completes to the same bytes; nothing outside .progress is
// ever partial).

#include "scenarios/datasets/dataset_generation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <sstream>
#include <thread>

#include "scenarios/datasets/bop_check.h"
#include "scenarios/datasets/bop_dataset.h"
#include "scenarios/datasets/bop_models.h"
#include "sim/check.h"
#include "sim/files.h"
#include "scenarios/datasets/bop_reader.h"
#include "tests/support/cli_run.h"
#include "tests/support/error_of.h"


namespace seeksim::scenarios {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr int kFrames = 12;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// Relative path -> bytes of every file under `dir`.
std::map<std::string, std::string> Tree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = Read(e.path());
  }
  return files;
}

GenerateOptions Small(const std::string& out) {
  GenerateOptions o;
  o.scenario = "st12_green_box";
  o.frames = kFrames;
  o.out = out;
  o.width = 160;
  o.height = 120;
  o.quiet = true;
  return o;
}

std::string Fresh(const std::string& name) {
  // Per process: ctest runs the tests of this suite in parallel processes, each with its own reference.
  const std::string dir = ::testing::TempDir() + "/dataset_test_" + std::to_string(getpid()) + "_" + name;
  fs::remove_all(dir);
  return dir;
}

class DatasetGenerationTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_dir_ = Fresh("reference");
    std::ostringstream log;
    GenerateDataset(Small(reference_dir_), log);
    reference_ = Tree(reference_dir_);
  }
  static std::string reference_dir_;
  static std::map<std::string, std::string> reference_;
};
std::string DatasetGenerationTest::reference_dir_;
std::map<std::string, std::string> DatasetGenerationTest::reference_;

TEST_F(DatasetGenerationTest, WritesTheBopLayoutWithConsistentLabels) {
  const fs::path d(reference_dir_);
  for (const char* f : {"dataset.json", "objects.json", "camera.json", "models/models_info.json", "models/obj_000001.ply",
                        "train/000000/scene_camera.json", "train/000000/scene_gt.json", "train/000000/scene_gt_info.json",
                        "train/000000/rgb/000000.png", "train/000000/depth/000011.png", "train/000000/mask/000000_000000.png"}) {
    EXPECT_TRUE(fs::is_regular_file(d / f)) << f;
  }
  EXPECT_FALSE(fs::exists(d / ".progress"));
  const auto camera = nlohmann::json::parse(Read(d / "train/000000/scene_camera.json"));
  const auto gt = nlohmann::json::parse(Read(d / "train/000000/scene_gt.json"));
  const auto info = nlohmann::json::parse(Read(d / "train/000000/scene_gt_info.json"));
  const auto objects = nlohmann::json::parse(Read(d / "objects.json"));
  ASSERT_EQ(camera.size(), static_cast<size_t>(kFrames));
  ASSERT_EQ(gt.size(), static_cast<size_t>(kFrames));
  int box_frames = 0;
  for (int i = 0; i < kFrames; ++i) {
    const std::string key = std::to_string(i);
    EXPECT_EQ(camera[key]["cam_K"].size(), 9u);
    EXPECT_EQ(camera[key]["depth_scale"], 1.0);
    ASSERT_EQ(gt[key].size(), info[key].size());
    char name[32];
    std::snprintf(name, sizeof name, "%06d", i);
    const cv::Mat depth = cv::imread((d / "train/000000/depth" / (std::string(name) + ".png")).string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(depth.type(), CV_16UC1);
    EXPECT_EQ(depth.cols, 160);
    for (size_t k = 0; k < gt[key].size(); ++k) {
      char mask_name[48];
      std::snprintf(mask_name, sizeof mask_name, "%06d_%06zu.png", i, k);
      const cv::Mat mask = cv::imread((d / "train/000000/mask_visib" / mask_name).string(), cv::IMREAD_GRAYSCALE);
      ASSERT_FALSE(mask.empty()) << mask_name;
      EXPECT_EQ(cv::countNonZero(mask), info[key][k]["px_count_visib"].get<int>()) << mask_name;
      const std::string object = objects[std::to_string(gt[key][k]["obj_id"].get<int>())]["name"];
      if (object == "green_box") {
        ++box_frames;
        // The box's centre lies in front of the camera, within the view's 0.35-0.9 m height (+ the arm's reach).
        const double z = gt[key][k]["cam_t_m2c"][2];
        EXPECT_GT(z, 250);
        EXPECT_LT(z, 1000);
      }
    }
  }
  EXPECT_GE(box_frames, 3);  // half the views look near the box
  EXPECT_FALSE(fs::exists(d / "test_targets_bop19.json"));  // a train split
  // The catalogue's ids: 1 is the green box in every dataset; the ST12 is not annotated.
  EXPECT_EQ(objects["1"]["name"], "green_box");
  for (const auto& [id, o] : objects.items()) EXPECT_NE(o["body"], "st12") << id;
  const auto dataset = nlohmann::json::parse(Read(d / "dataset.json"));
  EXPECT_EQ(dataset["seed"], 1);
  EXPECT_EQ(dataset["scenario"], "st12_green_box");
  EXPECT_FALSE(dataset.contains("shard"));
}

// Every BOP rule of bop_check.h holds on a generated dataset of each kind of scene: the masks, counts
// and boxes, and the models posed by scene_gt against the masks and the depth.
TEST_F(DatasetGenerationTest, EveryKindOfSceneGivesADatasetWithNoBopViolation) {
  {
    BopCheckOptions check;
    check.dir = reference_dir_;
    const BopCheckReport r = CheckBopDataset(check);
    EXPECT_EQ(r.violations(), 0) << r.Table();
    EXPECT_EQ(r.frames, kFrames);
    for (const BopRule& rule : r.rules) {
      if (rule.name != "test_targets") {
        EXPECT_GT(rule.checked, 0) << rule.name;
      }
    }
  }
  for (const char* scenario : {"drawer_detection", "pointing_hand_detection", "green_box_occluded"}) {
    GenerateOptions o = Small(Fresh(std::string("kind_") + scenario));
    o.scenario = scenario;
    o.frames = 3;
    o.split = "test";
    std::ostringstream log;
    GenerateDataset(o, log);
    BopCheckOptions check;
    check.dir = o.out;
    const BopCheckReport r = CheckBopDataset(check);
    EXPECT_EQ(r.violations(), 0) << scenario << "\n" << r.Table();
    EXPECT_TRUE(fs::is_regular_file(fs::path(o.out) / "test_targets_bop19.json")) << scenario;
    EXPECT_TRUE(fs::is_directory(fs::path(o.out) / "test/000000/mask")) << scenario;
  }
}

// At the scenario's own 640x480 the table's top spans 780 px, seen obliquely: check-bop's reference
// depth rasterizes it without the holes through which its underside once showed (issue 44).
TEST_F(DatasetGenerationTest, ADatasetAtTheDefaultResolutionHasNoBopViolation) {
  GenerateOptions o = Small(Fresh("default_resolution"));
  o.scenario = "pointing_hand_detection";
  o.frames = 2;
  o.width = o.height = 0;
  std::ostringstream log;
  GenerateDataset(o, log);
  BopCheckOptions check;
  check.dir = o.out;
  const BopCheckReport r = CheckBopDataset(check);
  EXPECT_EQ(r.violations(), 0) << r.Table();
  EXPECT_GT(r.rules[std::find_if(r.rules.begin(), r.rules.end(), [](const BopRule& x) { return x.name == "model_depth"; }) - r.rules.begin()].checked, 0);
}

// check-bop finds what it checks: a mask, a count and a pose broken in turn are each one violation of their rule.
TEST_F(DatasetGenerationTest, CheckBopFindsABrokenMaskCountAndPose) {
  const std::string dir = Fresh("broken");
  fs::copy(reference_dir_, dir, fs::copy_options::recursive);
  const fs::path scene = fs::path(dir) / "train/000000";
  auto violations_of = [&](const std::string& rule) {
    BopCheckOptions check;
    check.dir = dir;
    for (const BopRule& r : CheckBopDataset(check).rules) {
      if (r.name == rule) return r.violations;
    }
    return -1LL;
  };
  ASSERT_EQ(violations_of("counts"), 0);
  nlohmann::ordered_json info = nlohmann::ordered_json::parse(Read(scene / "scene_gt_info.json"));
  info["0"][0]["px_count_valid"] = info["0"][0]["px_count_valid"].get<int>() + 1;
  std::ofstream(scene / "scene_gt_info.json") << info.dump(2);
  EXPECT_EQ(violations_of("counts"), 1);
  cv::Mat mask = cv::imread((scene / "mask_visib/000000_000000.png").string(), cv::IMREAD_UNCHANGED);
  mask.setTo(255);
  cv::imwrite((scene / "mask_visib/000000_000000.png").string(), mask);
  EXPECT_GE(violations_of("masks"), 1);
  nlohmann::ordered_json gt = nlohmann::ordered_json::parse(Read(scene / "scene_gt.json"));
  for (auto& [key, instances] : gt.items()) {
    for (auto& g : instances) g["cam_t_m2c"][0] = g["cam_t_m2c"][0].get<double>() + 80;  // 8 cm to the side
  }
  std::ofstream(scene / "scene_gt.json") << gt.dump(2);
  EXPECT_GE(violations_of("model_mask"), 1);
}

// check-bop checks what the BOP format promises (issue 44): each file an object and not empty,
// numbers where numbers belong, objects in front of the camera, positive scales and sizes, whole
// models. BopReader (learn-order, train-cpt --dataset) refuses the same damage.
TEST_F(DatasetGenerationTest, CheckBopAndTheReaderRefuseWhatTheFormatForbids) {
  const std::string dir = Fresh("forbidden");
  const fs::path scene = fs::path(dir) / "train/000000";
  struct Damage {
    const char* rule;
    const char* first;  // a part of the rule's first violation
    std::function<void()> apply;
  };
  const auto edit = [&](const fs::path& file, const std::function<void(nlohmann::ordered_json&)>& change) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(Read(file));
    change(j);
    std::ofstream(file) << j.dump(2);
  };
  const std::string model = (fs::path(dir) / "models" / fs::directory_iterator(fs::path(reference_dir_) / "models")->path().filename()).string();
  const std::vector<Damage> damages = {
      {"types", "objects.json is a JSON array, not an object", [&] { std::ofstream(fs::path(dir) / "objects.json") << "[]"; }},
      {"layout", "objects.json holds no object", [&] { std::ofstream(fs::path(dir) / "objects.json") << "{}"; }},
      {"poses", "puts the object behind the camera", [&] { edit(scene / "scene_gt.json", [](auto& j) { j["0"][0]["cam_t_m2c"][2] = -500; }); }},
      {"camera", "depth_scale 0 must be > 0", [&] { edit(scene / "scene_camera.json", [](auto& j) { j["0"]["depth_scale"] = 0; }); }},
      {"models", "must be > 0 mm", [&] { edit(fs::path(dir) / "models/models_info.json", [](auto& j) { j.begin().value()["diameter"] = -3; }); }},
      {"types", "field 'size_x' = \"big\" is not a number",
       [&] { edit(fs::path(dir) / "models/models_info.json", [](auto& j) { j.begin().value()["size_x"] = "big"; }); }},
      {"types", "field 'px_count_all' = \"x\" is not a whole number", [&] { edit(scene / "scene_gt_info.json", [](auto& j) { j["0"][0]["px_count_all"] = "x"; }); }},
      {"layout", "element 'face' count 4000000000", [&] {
         std::string bytes = Read(model);
         const size_t at = bytes.find("element face ");
         bytes.replace(at, bytes.find('\n', at) - at, "element face 4000000000");
         std::ofstream(model, std::ios::binary) << bytes;
       }},
      {"layout", "the PLY file is empty", [&] { std::ofstream(model, std::ios::trunc); }},
  };
  for (const Damage& d : damages) {
    fs::remove_all(dir);
    fs::copy(reference_dir_, dir, fs::copy_options::recursive);
    d.apply();
    BopCheckOptions check;
    check.dir = dir;
    const BopCheckReport r = CheckBopDataset(check);
    const auto rule = std::find_if(r.rules.begin(), r.rules.end(), [&](const BopRule& x) { return x.name == d.rule; });
    ASSERT_NE(rule, r.rules.end()) << d.rule;
    EXPECT_GE(rule->violations, 1) << d.first << "\n" << r.Table();
    EXPECT_THAT(rule->first, HasSubstr(d.first)) << r.Table();
  }
  // The reader: a pose behind the camera, a camera.json that is not JSON.
  fs::remove_all(dir);
  fs::copy(reference_dir_, dir, fs::copy_options::recursive);
  edit(scene / "scene_gt.json", [](auto& j) { j["0"][0]["cam_t_m2c"][2] = -500; });
  EXPECT_THAT(testing::ErrorOf([&] { BopReader(dir).Frame(0, false); }), HasSubstr("instance 0: cam_t_m2c z = -500 mm puts the object behind the camera"));
  std::ofstream(fs::path(dir) / "camera.json") << "not json";
  EXPECT_THAT(testing::ErrorOf([&] { BopReader reader(dir); }), HasSubstr("camera.json"));
}

TEST_F(DatasetGenerationTest, ThreeShardsMergeIntoTheSameBytes) {
  std::vector<std::string> shards;
  for (int s = 0; s < 3; ++s) {
    GenerateOptions o = Small(Fresh("shard" + std::to_string(s)));
    o.shard_index = s;
    o.shard_count = 3;
    std::ostringstream log;
    EXPECT_EQ(GenerateDataset(o, log).frames, 4);
    shards.push_back(o.out);
  }
  const std::string merged = Fresh("merged");
  MergeBopDatasets({shards[2], shards[0], shards[1]}, merged);
  EXPECT_EQ(Tree(merged), reference_);
  // A shard missing or given twice is refused, naming it.
  try {
    MergeBopDatasets({shards[0], shards[0], shards[1]}, Fresh("bad_merge"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("given twice"));
  }
  EXPECT_THROW(MergeBopDatasets({shards[0], shards[1]}, Fresh("bad_merge2")), Error);
  EXPECT_THROW(MergeBopDatasets({reference_dir_}, Fresh("bad_merge3")), Error);
}

TEST_F(DatasetGenerationTest, MergeRefusesShardsThatLackFrames) {
  std::vector<std::string> shards;
  for (int s = 0; s < 2; ++s) {
    GenerateOptions o = Small(Fresh("lacking" + std::to_string(s)));
    o.frames = 4;
    o.shard_index = s;
    o.shard_count = 2;
    std::ostringstream log;
    GenerateDataset(o, log);
    shards.push_back(o.out);
  }
  auto error_of = [&] {
    try {
      MergeBopDatasets(shards, Fresh("lacking_merged"));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const fs::path image = fs::path(shards[0]) / "train/000000/rgb/000000.png";
  const std::string bytes = Read(image);
  fs::remove(image);
  EXPECT_THAT(error_of(), HasSubstr("merge: shard '" + shards[0] + "' lacks " + image.string() + " (frame 0)"));
  // A damaged image or model is refused, not copied.
  std::ofstream(image, std::ios::binary) << "PNG\n\n\n";
  EXPECT_THAT(error_of(), HasSubstr(image.string() + ": not a PNG file"));
  std::ofstream(image, std::ios::binary) << bytes;
  for (const auto& e : fs::directory_iterator(fs::path(shards[1]) / "models")) {
    if (e.path().extension() != ".ply") continue;
    const std::string ply = Read(e.path());
    std::ofstream(e.path(), std::ios::trunc);
    EXPECT_THAT(error_of(), HasSubstr(e.path().string() + ": the PLY file is empty"));
    std::ofstream(e.path(), std::ios::binary) << ply;
    break;
  }
  // Shards that claim more frames than they hold (the request says 6, each holds 2).
  for (const std::string& shard : shards) {
    const fs::path request = fs::path(shard) / "dataset.json";
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(Read(request));
    j["frames"] = 6;
    std::ofstream(request) << j.dump(2) << "\n";
  }
  EXPECT_THAT(error_of(), HasSubstr("lacks frame 4 of shard 0/2"));
}

TEST_F(DatasetGenerationTest, ASecondRunIntoTheSameDirectoryIsRefused) {
  const std::string dir = Fresh("locked");
  fs::create_directories(dir);
  const sim::FileLock held(dir, sim::FileLock::Mode::kFailIfHeld, "the test");  // as a running generate holds it
  const testing::CliRun r = testing::Seeksim("generate --scenario st12_green_box --frames 2 --width 160 --height 120 --out " + dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("--out '" + dir + "' is in use by another run"));
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST_F(DatasetGenerationTest, QuietWorkersPrintNothing) {
  const std::string dir = Fresh("quiet_workers");
  const testing::CliRun r = testing::Seeksim("generate --scenario st12_green_box --frames 4 --width 160 --height 120 --workers 2 --quiet --out " + dir);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("ETA")));  // no progress bar, only the summary
  EXPECT_THAT(r.output, HasSubstr("rendered by this run"));
}

TEST_F(DatasetGenerationTest, AFullDiskStopsCleanlyAndResumesToTheSameBytes) {
  // A file system too small for the dataset; needs root to mount (CI and ./run.sh have it), skipped otherwise.
  const std::string dir = Fresh("full_disk");
  fs::create_directories(dir);
  if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=160k") != 0) GTEST_SKIP() << "cannot mount a small tmpfs (not root)";
  const std::string out = dir + "/ds";
  std::ostringstream log;
  std::string error;
  try {
    GenerateDataset(Small(out), log);
  } catch (const std::exception& e) {
    error = e.what();
  }
  // Nothing outside .progress/ is partial: every file there is whole (a PNG that decodes, JSON that parses).
  std::vector<std::string> partial;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    const std::string rel = fs::relative(e.path(), out).string();
    if (!e.is_regular_file() || rel.starts_with(".progress")) continue;
    if (e.path().extension() == ".png" && cv::imread(e.path().string(), cv::IMREAD_UNCHANGED).empty()) partial.push_back(rel);
    if (e.file_size() == 0) partial.push_back(rel);
    if (e.path().extension() == ".ply" && testing::ErrorOf([&] { ReadPlyModel(e.path().string()); }) != "no error") partial.push_back(rel);
  }
  // Space is freed: the same run completes to the bytes of the uninterrupted one.
  ::mount("tmpfs", dir.c_str(), "tmpfs", MS_REMOUNT, "size=64m");
  GenerateDataset(Small(out), log);
  const auto resumed = Tree(out);
  ::umount(dir.c_str());
  EXPECT_THAT(error, HasSubstr("No space left on device"));
  EXPECT_TRUE(partial.empty()) << partial.front();
  EXPECT_EQ(resumed, reference_);
}

bool RunAndKill(const std::vector<std::string>& args, std::chrono::milliseconds delay);

TEST_F(DatasetGenerationTest, TwoWorkersWriteTheSameBytesAsOne) {
  // Workers are processes of the seeksim program itself, so this goes through the CLI.
  const std::string dir = Fresh("workers");
  EXPECT_TRUE(RunAndKill({"generate", "--scenario", "st12_green_box", "--frames", std::to_string(kFrames), "--width",
                          "160", "--height", "120", "--out", dir, "--workers", "2"},
                         std::chrono::milliseconds(120000)));
  EXPECT_EQ(Tree(dir), reference_);
}

TEST_F(DatasetGenerationTest, ResumesAfterAnInterruptionAndRefusesAnotherRequest) {
  const std::string dir = Fresh("resume");
  fs::create_directories(dir);
  fs::copy(reference_dir_, dir, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  // Already complete: nothing is rendered.
  std::ostringstream log;
  GenerateReport r = GenerateDataset(Small(dir), log);
  EXPECT_TRUE(r.already_complete);
  EXPECT_EQ(r.rendered, 0);
  // Another request into the same directory is refused.
  GenerateOptions other = Small(dir);
  other.seed = 99;
  try {
    GenerateDataset(other, log);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("holds another dataset"));
  }
  // A directory with other files is refused too.
  const std::string busy = Fresh("busy");
  fs::create_directories(busy);
  std::ofstream(busy + "/notes.txt") << "mine";
  EXPECT_THROW(GenerateDataset(Small(busy), log), Error);
}

// Runs seeksim generate and kills it with SIGKILL after `delay`; returns whether it had finished.
bool RunAndKill(const std::vector<std::string>& args, std::chrono::milliseconds delay) {
  const pid_t pid = testing::SpawnSeeksim(args);
  EXPECT_GT(pid, 0);
  const auto until = std::chrono::steady_clock::now() + delay;
  int status = 0;
  while (std::chrono::steady_clock::now() < until) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) && WEXITSTATUS(status) == 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// Every file outside .progress is whole: PNGs decode at the dataset's size, JSON parses, PLY models
// have their header.
void ExpectNothingPartial(const fs::path& dir) {
  if (!fs::exists(dir)) return;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    if (it->path().filename() == ".progress") {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file()) continue;
    const std::string p = it->path().string();
    if (it->path().extension() == ".png") {
      const cv::Mat image = cv::imread(p, cv::IMREAD_UNCHANGED);
      ASSERT_FALSE(image.empty()) << "partial image " << p;
      EXPECT_EQ(image.cols, 160) << p;
    } else if (it->path().extension() == ".json") {
      bool parses = true;
      try {
        const nlohmann::json parsed = nlohmann::json::parse(Read(it->path()));
        parses = !parsed.is_discarded();
      } catch (const nlohmann::json::exception&) {
        parses = false;
      }
      EXPECT_TRUE(parses) << "partial JSON " << p;
    } else if (it->path().extension() == ".ply") {
      // The object models, written (each whole, through a temporary name) when the frames are done:
      // a kill during the finish leaves some of them.
      const std::string ply = Read(it->path());
      EXPECT_EQ(ply.rfind("ply\n", 0), 0u) << "not a PLY " << p;
      EXPECT_NE(ply.find("end_header"), std::string::npos) << "partial PLY " << p;
    } else {
      ADD_FAILURE() << "unexpected file " << p;
    }
  }
}

int Records(const std::string& dir) {
  int n = 0;
  std::error_code ec;
  for (fs::directory_iterator it(fs::path(dir) / ".progress" / "frames", ec), end; !ec && it != end; it.increment(ec)) ++n;
  return n;
}

// Runs seeksim generate into `dir` and kills it with SIGKILL once `more` frames beyond the first
// `before` are recorded, plus `extra_ms` (so kills land at any point of writing a frame); returns
// whether it finished first.
bool RunAndKillAfterFrames(const std::vector<std::string>& args, const std::string& dir, int before, int more, int extra_ms) {
  const pid_t pid = testing::SpawnSeeksim(args);
  EXPECT_GT(pid, 0);
  int status = 0;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < give_up) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (Records(dir) >= before + more) {
      std::this_thread::sleep_for(std::chrono::milliseconds(extra_ms));
      break;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

TEST_F(DatasetGenerationTest, SurvivesTwentyFiveKillsAndCompletesToTheSameBytes) {
  // Each kill is placed by progress, not by the clock (CI machines are loaded and slow): after a
  // seeded number of new frames (0 = during start-up) and a seeded extra 0-20 ms, within a frame.
  constexpr int kKillFrames = 48;
  GenerateOptions whole = Small(Fresh("kill_reference"));
  whole.frames = kKillFrames;
  std::ostringstream log;
  GenerateDataset(whole, log);
  const std::string dir = Fresh("killed");
  const std::vector<std::string> args = {"generate", "--scenario", "st12_green_box", "--frames", std::to_string(kKillFrames),
                                         "--width", "160", "--height", "120", "--out", dir, "--quiet"};
  std::mt19937_64 rng(2026);
  int kills = 0, kills_while_writing = 0, completions = 0;
  for (int round = 0; round < 80 && kills < 25; ++round) {
    const int before = fs::exists(fs::path(dir) / "dataset.json") ? kKillFrames : Records(dir);
    if (before >= kKillFrames - 2) {
      // Nearly or wholly done: let it finish, then start again from scratch for more kills.
      EXPECT_TRUE(RunAndKillAfterFrames(args, dir, before, kKillFrames, 0));
      ++completions;
      fs::remove_all(dir);
      continue;
    }
    const int more = std::uniform_int_distribution<int>(0, std::min(12, kKillFrames - 2 - before))(rng);
    const int extra_ms = std::uniform_int_distribution<int>(0, 20)(rng);
    if (RunAndKillAfterFrames(args, dir, before, more, extra_ms)) {
      ++completions;
      fs::remove_all(dir);
      continue;
    }
    ++kills;
    ExpectNothingPartial(dir);
    if (HasFailure()) return;
    if (Records(dir) > 0 && !fs::exists(fs::path(dir) / "dataset.json")) ++kills_while_writing;
  }
  std::printf("kills: %d, of which %d after frames were written; %d completed runs between\n", kills,
              kills_while_writing, completions);
  EXPECT_GE(kills, 20);
  EXPECT_GE(kills_while_writing, 10);
  // The rerun completes what the kills left.
  EXPECT_TRUE(RunAndKillAfterFrames(args, dir, 0, 10 * kKillFrames, 0));
  EXPECT_EQ(Tree(dir), Tree(whole.out));
}

}  // namespace
}  // namespace seeksim::scenarios
