// Training and reading from a stored dataset: the reader gives back the frames
// the generator wrote, and the CPT counts over a green_box dataset are labelled
// by its ground truth.

#include "scenarios/training/dataset_training.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "detector/graph/check_order.h"
#include "detector/graph/template_graph.h"
#include "scenarios/datasets/bop_reader.h"
#include "scenarios/datasets/dataset_generation.h"
#include "scenarios/experiments/derived_seed.h"
#include "scenarios/datasets/frame_source.h"
#include "scenarios/experiments/scenario_file.h"
#include "sim/check.h"

namespace seeksim::scenarios {
namespace {

std::string Generate(const std::string& scenario, int frames, const std::string& name) {
  GenerateOptions o;
  o.scenario = scenario;
  o.frames = frames;
  o.out = ::testing::TempDir() + "/dataset_training_" + std::to_string(getpid()) + "_" + name;
  o.width = 320;
  o.height = 240;
  o.quiet = true;
  std::filesystem::remove_all(o.out);
  std::ostringstream log;
  GenerateDataset(o, log);
  return o.out;
}

TEST(DatasetTrainingTest, TheReaderGivesBackWhatTheGeneratorRendered) {
  const std::string dir = Generate("st12_green_box", 3, "reader");
  const BopReader reader(dir);
  EXPECT_EQ(reader.frames(), 3);
  std::unique_ptr<FrameSource> source = MakeFrameSource(OpenScenario("st12_green_box"), 320, 240);
  const SourceFrame rendered = source->Render(2, DerivedSeed(1, 2));
  const BopFrame stored = reader.Frame(2, true);
  EXPECT_EQ(cv::norm(stored.frame.rgb, rendered.frame.rgb, cv::NORM_INF), 0.0);
  double worst = 0;
  for (int r = 0; r < 240; ++r) {
    for (int c = 0; c < 320; ++c) {
      const float a = stored.frame.depth.at<float>(r, c), b = rendered.frame.depth.at<float>(r, c);
      if (std::isfinite(b) && b < 65) worst = std::max(worst, double(std::abs(a - b)));
    }
  }
  EXPECT_LE(worst, 0.0005 + 1e-6);  // millimetre PNG
  EXPECT_LT((stored.frame.X_BC.matrix() - rendered.frame.X_BC.matrix()).norm(), 1e-9);
  EXPECT_NEAR(stored.frame.intrinsics.fx, rendered.frame.intrinsics.fx, 1e-9);
  ASSERT_EQ(stored.objects.size(), rendered.instances.size());
  ASSERT_FALSE(stored.objects.empty());
  for (size_t k = 0; k < stored.objects.size(); ++k) {
    EXPECT_EQ(stored.objects[k].visible_pixels, rendered.instances[k].px_count_visib) << stored.objects[k].name;
    EXPECT_LT((stored.objects[k].X_BM.matrix() - (rendered.frame.X_BC * rendered.instances[k].X_CM).matrix()).norm(), 1e-6);
  }
  EXPECT_THROW(reader.Frame(3), Error);
  EXPECT_THROW(BopReader(dir + "/000000"), Error);
}

TEST(DatasetTrainingTest, CptCountsOverADatasetAreLabelledByItsGroundTruth) {
  GreenBoxTrainingOptions train;
  train.samples_per_class = 60;
  train.width = 320;
  train.height = 240;
  std::ostringstream log;
  const std::string base = ::testing::TempDir() + "/dataset_training_base_model";
  TrainGreenBox(train, log).model.Save(base);
  const std::string dir = Generate("st12_green_box", 24, "cpt");
  const GreenBoxTrainingResult r = TrainCptFromDataset(dir, base, log);
  EXPECT_EQ(r.images, 24);
  ASSERT_EQ(r.samples.size(), 24u * 5);  // the framed region and its four sub-regions
  int present = 0;
  for (const ScoreSample& s : r.samples) present += s.present;
  EXPECT_GT(present, 4) << log.str();   // half the views look near the box
  EXPECT_LT(present, 24 * 5 / 2);
  for (int sensor = 0; sensor < 3; ++sensor) {
    double t = 0, f = 0;
    for (const bool partial : {false, true}) {  // each sample is counted in its view's tables
      for (int level = 0; level < 4; ++level) {
        t += r.model.cpt.counts(partial)[sensor][1][level], f += r.model.cpt.counts(partial)[sensor][0][level];
      }
    }
    EXPECT_EQ(t, present);
    EXPECT_EQ(f, 24 * 5 - present);
  }
  // Present regions score green: most of them reach the colour test's upper levels.
  double colour_high = 0;
  for (const bool partial : {false, true}) {
    for (int level = 2; level < 4; ++level) colour_high += r.model.cpt.counts(partial)[0][1][level];
  }
  EXPECT_GT(colour_high, 0.6 * present);
  // A detection dataset has no green box to count.
  const std::string drawers = Generate("drawer_detection", 1, "drawers");
  EXPECT_THROW(TrainCptFromDataset(drawers, base, log), Error);
}

TEST(DatasetTrainingTest, AnOrderLearnedOnOneDatasetIsReplayedOnAnother) {
  const std::string train = Generate("drawer_detection", 6, "order_train");
  GenerateOptions o;
  o.scenario = "drawer_detection";
  o.frames = 6;
  o.seed = 2;
  o.width = 320;
  o.height = 240;
  o.quiet = true;
  o.out = ::testing::TempDir() + "/dataset_training_order_test";
  std::filesystem::remove_all(o.out);
  std::ostringstream log;
  GenerateDataset(o, log);
  const std::string path = ::testing::TempDir() + "/dataset_training_order.json";
  const OrderFromDataset r = LearnOrderFromDataset(train, o.out, "handle_drawer", "greedy", path, log);
  const detector::graph::TargetTemplates target =
      detector::graph::TargetTemplates::Load(detector::graph::ShippedTemplatePath("handle_drawer"));
  EXPECT_EQ(r.order.size(), target.constraints.size());
  EXPECT_EQ(r.train_frames, 6);
  EXPECT_EQ(r.test_frames, 6);
  EXPECT_GT(r.test_ms_per_frame, 0);
  EXPECT_GT(r.test_file_order_ms_per_frame, 0);
  // The file loads as an order for the detector and carries where it came from.
  EXPECT_EQ(detector::graph::LoadOrder(path, target).order.size(), target.constraints.size());
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["provenance"]["dataset"], train);
  EXPECT_EQ(j["provenance"]["dataset_seed"], 1);
  EXPECT_EQ(j["provenance"]["test_dataset"], o.out);
  EXPECT_TRUE(j["provenance"].contains("git_revision"));
}

TEST(DatasetTrainingTest, LearnOrderRefusesAnotherKindOrTarget) {
  std::ostringstream log;
  const std::string boxes = Generate("st12_green_box", 1, "order_of_boxes");
  const std::string path = ::testing::TempDir() + "/dataset_training_refused_order.json";
  try {
    LearnOrderFromDataset(boxes, "", "handle_drawer", "greedy", path, log);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(boxes + ": a check order is learned over a detection dataset, not a 'green_box' one"));
  }
  const std::string drawers = Generate("drawer_detection", 1, "order_of_drawers");
  try {
    LearnOrderFromDataset(drawers, "", "pointing_hand", "greedy", path, log);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("the dataset was generated for target 'handle_drawer', not 'pointing_hand'"));
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace seeksim::scenarios
