#include "scenarios/training/region_samples.h"

#include <algorithm>

#include "planner/region.h"
#include "planner/region_search.h"
#include "scenarios/experiments/view_options.h"
#include "sim/check.h"

namespace seeksim::scenarios {
namespace fusion = detector::fusion;

std::vector<ScoreSample> ScoreUnits(const fusion::FusionDetector& detector, const sim::SensorFrame& frame,
                                    const Eigen::Isometry3d& X_BC, const Eigen::Vector3d& truth, double border,
                                    const std::vector<Eigen::Vector2d>& lookalikes, bool truth_shows,
                                    const std::vector<Eigen::Vector2d>& hidden_lookalikes) {
  auto prepared = detector.Prepare(frame, X_BC);
  const double tan_half_fov = std::tan(frame.intrinsics.vertical_fov() / 2);
  planner::Region region;
  region.centre = X_BC.translation().head<2>();
  region.half = Eigen::Vector2d::Constant(X_BC.translation().z() * tan_half_fov - border);
  std::vector<planner::Region> units = planner::Split(region, 0.15);
  units.push_back(region);
  std::vector<ScoreSample> samples;
  for (const planner::Region& unit : units) {
    const detector::fusion::ImageRegion roi = planner::RegionRoi(unit, 0.0, frame.intrinsics, X_BC, ViewOptions{}.catch_margin);
    ScoreSample x;
    const fusion::FusionDetector::Judgement judged = detector.Judge(prepared, roi);
    x.scores = judged.scores;
    x.seconds = judged.seconds;
    planner::Region catchment = unit;  // where the detector lets an object belong to the unit
    catchment.half += Eigen::Vector2d::Constant(ViewOptions{}.catch_margin);
    x.present = truth.allFinite() && catchment.Contains(truth.head<2>());
    if (x.present && !truth_shows) continue;  // neither class: the box is there but barely shows
    auto holds = [&](const Eigen::Vector2d& p) { return catchment.Contains(p); };
    if (std::any_of(hidden_lookalikes.begin(), hidden_lookalikes.end(), holds)) continue;  // neither, as for the box
    x.lookalike = std::any_of(lookalikes.begin(), lookalikes.end(), holds);
    x.view_height = X_BC.translation().z();
    samples.push_back(x);
  }
  return samples;
}

fusion::FusionOptions LearnCutoffs(const std::vector<ScoreSample>& samples, fusion::FusionOptions base) {
  // From the full views (the paper's tables), where both classes have some; else from every sample.
  auto full = [&](const ScoreSample& x) { return x.scores.visible >= base.partial_below; };
  const bool by_full = std::any_of(samples.begin(), samples.end(), [&](const ScoreSample& x) { return full(x) && x.present; }) &&
                       std::any_of(samples.begin(), samples.end(), [&](const ScoreSample& x) { return full(x) && !x.present; });
  std::vector<double> present[fusion::kNumSensors], absent[fusion::kNumSensors];
  for (const ScoreSample& x : samples) {
    if (by_full && !full(x)) continue;
    for (int s = 0; s < fusion::kNumSensors; ++s) {
      if (const auto v = x.scores.reading(s)) (x.present ? present : absent)[s].push_back(*v);  // none: nothing to learn
    }
  }
  base.colour = fusion::LearnLevelThresholds(present[0], absent[0]);
  base.shape = fusion::LearnLevelThresholds(present[1], absent[1]);
  base.texture = fusion::LearnLevelThresholds(present[2], absent[2]);
  return base;
}

fusion::BayesNet CountSamples(const fusion::FusionModel& model, const std::vector<ScoreSample>& samples, double laplace) {
  const fusion::FusionDetector detector(model);
  fusion::BayesNet cpt(model.cpt.prior(), laplace);
  for (const ScoreSample& x : samples) cpt.Count(detector.Discretize(x.scores), x.present);
  return cpt;
}

fusion::SensorOrder LearnSampleSensorOrder(const fusion::FusionModel& model, const std::vector<ScoreSample>& samples) {
  const fusion::FusionDetector detector(model);
  std::vector<fusion::SensorSample> sensed;
  for (const ScoreSample& x : samples) sensed.push_back({detector.Discretize(x.scores), x.present, x.seconds});
  const planner::SearchOptions search;
  return fusion::LearnSensorOrder(model.cpt, sensed, {search.prior, search.min_prob, search.max_prob});
}

fusion::BayesNet CountCpt(const fusion::FusionModel& model, const std::vector<sim::RgbdFrame>& frames,
                          const std::vector<Eigen::Isometry3d>& poses, const std::vector<Eigen::Vector3d>& truths,
                          double border, std::vector<ScoreSample>* samples) {
  SEEKSIM_THROW_UNLESS(frames.size() == poses.size() && frames.size() == truths.size(), "CountCpt: sizes differ");
  const fusion::FusionDetector detector(model);
  std::vector<ScoreSample> all;
  for (size_t i = 0; i < frames.size(); ++i) {
    for (const ScoreSample& x : ScoreUnits(detector, frames[i], poses[i], truths[i], border)) all.push_back(x);
  }
  if (samples) samples->insert(samples->end(), all.begin(), all.end());
  return CountSamples(model, all, model.cpt.laplace());
}

}  // namespace seeksim::scenarios
