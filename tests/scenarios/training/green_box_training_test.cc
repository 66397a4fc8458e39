// Seed 001's training: balanced region samples, look-alikes among the negatives, cut-offs learned
// from the training's own scores, the paper's tables beside ours, and the model cache.

#include "scenarios/training/green_box_training.h"
#include "scenarios/training/training_tables.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <filesystem>
#include <sstream>

#include "scenarios/training/model_cache.h"
#include "sim/check.h"

namespace seeksim::scenarios {
namespace {

GreenBoxTrainingOptions Small() {
  GreenBoxTrainingOptions o;
  o.samples_per_class = 60;
  o.width = 320;
  o.height = 240;
  return o;
}

TEST(GreenBoxTrainingTest, SamplesAreBalancedAndTheCutOffsComeFromThem) {
  std::ostringstream log;
  const GreenBoxTrainingResult r = TrainGreenBox(Small(), log);
  int present = 0;
  for (const ScoreSample& s : r.samples) present += s.present;
  EXPECT_EQ(present, 60);
  EXPECT_EQ(static_cast<int>(r.samples.size()), 120);
  EXPECT_GE(r.present_seen, 60);
  EXPECT_GE(r.absent_seen, 60);
  // 60% of the absent samples hold a look-alike (Small() keeps the default share).
  int lookalike_absent = 0;
  for (const ScoreSample& s : r.samples) lookalike_absent += !s.present && s.lookalike;
  EXPECT_EQ(lookalike_absent, 36);
  EXPECT_GE(r.lookalike_seen, 36);
  // samples.csv: a header and one line a sample, the same scores.
  const std::string csv = SamplesCsv(r.samples);
  EXPECT_EQ(csv.rfind("colour,shape,texture,texture_read,visible,present,lookalike,view_height_m\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 121);
  // Every CPT row, full and partial views together, counts its class's 60 samples that its sensor
  // read (texture reads none where too little of the face shows), each in the view its visible
  // fraction gives; the cut-offs are the ones its samples give.
  int partial[2] = {0, 0}, unread[2][2] = {{0, 0}, {0, 0}};  // [o][partial]
  for (const ScoreSample& s : r.samples) {
    const bool is_partial = s.scores.visible < r.model.options.partial_below;
    partial[s.present] += is_partial;
    unread[s.present][is_partial] += !s.scores.texture_read;
  }
  for (int s = 0; s < detector::fusion::kNumSensors; ++s) {
    for (int o = 0; o < 2; ++o) {
      double full = 0, part = 0;
      for (double c : r.model.cpt.counts()[s][o]) full += c;
      for (double c : r.model.cpt.counts(true)[s][o]) part += c;
      const bool texture = s == 2;
      EXPECT_DOUBLE_EQ(full + part, 60.0 - (texture ? unread[o][0] + unread[o][1] : 0)) << "sensor " << s << " O=" << o;
      EXPECT_DOUBLE_EQ(part, partial[o] - (texture ? unread[o][1] : 0)) << "sensor " << s << " O=" << o;
    }
  }
  const detector::fusion::FusionOptions learned = LearnCutoffs(r.samples, detector::fusion::FusionOptions{});
  EXPECT_DOUBLE_EQ(r.model.options.texture.found, learned.texture.found);
  EXPECT_DOUBLE_EQ(r.model.options.shape.likely, learned.shape.likely);
  EXPECT_NE(r.model.options.texture.found, detector::fusion::FusionOptions{}.texture.found);
  EXPECT_NE(log.str().find("region samples:"), std::string::npos);
  // The tables print the paper's rows beside ours.
  EXPECT_NE(FormatCptTables(r.model.cpt).find("0.964"), std::string::npos);  // paper Table 1, T, C_Found
  // --laplace 0: the same counts, unsmoothed (a level no sample reached has likelihood 0).
  const detector::fusion::BayesNet plain = CountSamples(r.model, r.samples, 0.0);
  EXPECT_DOUBLE_EQ(plain.laplace(), 0.0);
  EXPECT_EQ(plain.counts(), r.model.cpt.counts());
  EXPECT_EQ(plain.counts(true), r.model.cpt.counts(true));
}

TEST(GreenBoxTrainingTest, ThePapersPlainCountsTrainToo) {
  // --laplace 0: the samples are scored before any is counted, by a network that cannot say yet which
  // candidate is likeliest; the counts are then plain.
  GreenBoxTrainingOptions o = Small();
  o.samples_per_class = 20;
  o.laplace = 0;
  std::ostringstream log;
  const GreenBoxTrainingResult r = TrainGreenBox(o, log);
  EXPECT_DOUBLE_EQ(r.model.cpt.laplace(), 0.0);
  EXPECT_EQ(static_cast<int>(r.samples.size()), 40);
  EXPECT_FALSE(r.model.cpt.empty());
}

TEST(GreenBoxTrainingTest, ThePaperProfileTrainsItsOwnSensorsAsSectionSixDidAndIsKeptSo) {
  namespace fusion = detector::fusion;
  GreenBoxTrainingOptions o = GreenBoxTrainingOptions::ForProfile(fusion::DetectorProfile::kPaper);
  o.samples_per_class = 40;
  o.width = 320;
  o.height = 240;
  std::ostringstream log;
  const GreenBoxTrainingResult r = TrainGreenBox(o, log);
  const fusion::FusionModel& m = r.model;
  EXPECT_EQ(m.profile, fusion::DetectorProfile::kPaper);
  ASSERT_TRUE(m.paper_background.has_value());
  EXPECT_NE(log.str().find("SVM"), std::string::npos);
  EXPECT_NE(log.str().find("equation 4"), std::string::npos);
  // Plain counts, no look-alike among the negatives, no partial-view table.
  EXPECT_DOUBLE_EQ(m.cpt.laplace(), 0.0);
  EXPECT_FALSE(m.cpt.has_partial());
  for (const ScoreSample& s : r.samples) EXPECT_FALSE(s.lookalike);
  // Algorithm 3 found the box in some present units (their texture was read on its quadrilateral) and
  // the SVM's colour separates the classes: present units score more colour than absent ones.
  int found = 0;
  double colour[2] = {0, 0};
  for (const ScoreSample& s : r.samples) {
    found += s.present && s.scores.texture > 0;
    colour[s.present] += s.scores.colour;
  }
  EXPECT_GT(found, 0);
  EXPECT_GT(colour[1], 5 * colour[0]);
  // model.json records the profile and the paper's background; it loads back as it was saved.
  const std::string dir = ::testing::TempDir() + "/paper_model";
  std::filesystem::remove_all(dir);
  m.Save(dir);
  const fusion::FusionModel back = fusion::FusionModel::Load(dir);
  EXPECT_EQ(back.profile, fusion::DetectorProfile::kPaper);
  ASSERT_TRUE(back.paper_background.has_value());
  EXPECT_DOUBLE_EQ(back.paper_background->log_threshold(), m.paper_background->log_threshold());
  EXPECT_EQ(back.paper_background->mixture().components().size(), m.paper_background->mixture().components().size());
  EXPECT_EQ(back.cpt.counts(), m.cpt.counts());
  // A seeksim model's options are not the paper's.
  const GreenBoxTrainingOptions seeksim = GreenBoxTrainingOptions::ForProfile(fusion::DetectorProfile::kSeeksim);
  EXPECT_GT(seeksim.laplace, 0);
  EXPECT_GT(seeksim.lookalike_rate, 0);
  EXPECT_NE(GreenBoxModelKey(seeksim), GreenBoxModelKey(GreenBoxTrainingOptions::ForProfile(fusion::DetectorProfile::kPaper)));
}

TEST(GreenBoxTrainingTest, BadOptionsAreErrorsBeforeAnyRendering) {
  std::ostringstream log;
  for (auto bad : {+[](GreenBoxTrainingOptions& x) { x.samples_per_class = 5; },
                   +[](GreenBoxTrainingOptions& x) { x.laplace = -1; },
                   +[](GreenBoxTrainingOptions& x) { x.luminosities = {}; },
                   +[](GreenBoxTrainingOptions& x) { x.lookalike_rate = 2; },
                   +[](GreenBoxTrainingOptions& x) { x.lookalike_share = 1; },
                   +[](GreenBoxTrainingOptions& x) { x.lookalike_rate = 0; },
                   +[](GreenBoxTrainingOptions& x) { x.occluder_rate = 1.5; },
                   +[](GreenBoxTrainingOptions& x) { x.min_visible_fraction = -0.1; }}) {
    GreenBoxTrainingOptions b = Small();
    bad(b);
    EXPECT_THROW(TrainGreenBox(b, log), Error);
  }
}

TEST(GreenBoxTrainingTest, TheCacheTrainsOnceAndKeysOnTheOptions) {
  const std::string root = ::testing::TempDir() + "/training_test_cache";
  std::filesystem::remove_all(root);
  std::ostringstream first, second;
  GreenBoxTrainingOptions tiny = Small();  // the cache's behaviour, not the model's quality
  tiny.samples_per_class = 20;
  const std::string dir = CachedGreenBoxModel(tiny, root, first);
  EXPECT_TRUE(std::filesystem::exists(dir + "/model.json"));
  EXPECT_NE(first.str().find("training one now"), std::string::npos);
  EXPECT_EQ(CachedGreenBoxModel(tiny, root, second), dir);
  EXPECT_EQ(second.str(), "");  // loaded, not trained
  GreenBoxTrainingOptions other = Small();
  other.seed = 2;
  EXPECT_NE(GreenBoxModelKey(other), GreenBoxModelKey(Small()));
  EXPECT_EQ(GreenBoxModelKey(Small()), GreenBoxModelKey(Small()));
  // Every training option is in the key: the look-alike share, the bench, the visible fraction, the
  // fit's floor prior and the partial-view cut too.
  GreenBoxTrainingOptions share = Small(), prior = Small(), bench = Small(), visible = Small(), partial = Small();
  partial.fusion.partial_below = 0.7;
  share.lookalike_share = 0.3;
  prior.fusion.floor_sigma_m = 0.01;
  bench.occluder_rate = 0.1;
  visible.min_visible_fraction = 0.7;
  for (const GreenBoxTrainingOptions& o : {share, prior, bench, visible, partial}) EXPECT_NE(GreenBoxModelKey(o), GreenBoxModelKey(Small()));
}

}  // namespace
}  // namespace seeksim::scenarios
