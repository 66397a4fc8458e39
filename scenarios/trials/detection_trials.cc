#include "scenarios/trials/detection_trials.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <sstream>

#include "detector/graph/target_detector.h"
#include "scenarios/experiments/build_info.h"
#include "scenarios/experiments/derived_seed.h"
#include "scenarios/experiments/statistics.h"
#include "scenarios/setup/target_dataset.h"
#include "scenarios/trials/target_scoring.h"
#include "sim/check.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios {

DetectionSummary RunDetectionTrials(const DetectionScenario& s, std::ostream& progress) {
  s.faults.Validate(s.name + ": faults");
  const detector::graph::TargetDetector detector = detector::graph::TargetDetector::Load(s.template_file.empty() ? s.target : s.template_file, s.order_file);
  const sim::SensorNoiseOptions noise = sim::SensorNoiseOptions::FromName(s.noise);
  detector::graph::SegmentationOptions segmentation;
  TargetScene scene(s.target);
  DetectionSummary summary;
  std::vector<double> views, errors;
  double wall = 0;
  for (int i = 0; i < s.trials; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    std::mt19937_64 rng(DerivedSeed(s.seed, i));
    DetectionTrial t;
    t.index = i;
    t.present = std::uniform_real_distribution<double>(0, 1)(rng) >= s.absent_rate;
    try {
      const Eigen::Vector3d look = scene.Place(t.present, rng);
      bool done = false;
      for (int attempt = 0; !done && attempt < 20 * s.views && t.views < s.views; ++attempt) {
        std::optional<sim::RgbdFrame> frame = scene.View(look, rng, s.width, s.height, s.faults.luminosity);
        if (!frame) continue;  // the arm cannot reach this view: draw another
        ++t.views;
        sim::ApplySensorNoise(noise, rng, *frame);
        sim::ApplyFrameFaults(s.faults, rng, *frame);
        if (sim::DrawDroppedFrame(s.faults, rng)) {
          ++t.lost_views;
          t.messages.push_back("frame lost (injected fault)");
          continue;
        }
        detector::graph::GraphDetections found;
        TargetTruth truth;
        try {
          sim::MaybeThrowDetectorFault(s.faults, rng);
          const detector::graph::SceneGraph graph = detector::graph::SceneGraph::Build(*frame, segmentation);
          found = detector.Detect(graph);
          truth = scene.Truth(nullptr, *frame, segmentation.downsample);  // scoring only
        } catch (const std::exception& e) {
          ++t.lost_views;
          t.messages.push_back(std::string("detector failed: ") + e.what());
          continue;
        }
        TargetScore score;
        ScoreFrame(found, truth, score);
        t.detections = static_cast<int>(found.drawers.size() + found.pointing.size());
        t.success = t.present ? score.tp == 1 : t.detections == 0;
        if (score.tp == 1) t.error_mm = score.position_mm.front();
        summary.false_positives += score.fp;
        summary.missed += score.fn;
        done = true;
      }
      if (!done) t.error = t.views == 0 ? "no view of the target was reachable" : "every view was lost (" + t.messages.back() + ")";
    } catch (const std::exception& e) {
      t.error = e.what();  // the simulation or a view failed: an outcome of this trial
    }
    summary.present += t.present;
    summary.success_rate += t.success;
    summary.trial_errors += !t.error.empty();
    summary.lost_views += t.lost_views;
    views.push_back(t.views);
    if (t.success && t.present) errors.push_back(t.error_mm);
    const double trial_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    wall += trial_wall;
    progress << "trial " << i + 1 << "/" << s.trials << ": " << (t.present ? "present" : "absent") << ", " << t.views
             << " view(s), " << t.lost_views << " lost, " << t.detections << " detection(s)";
    if (!t.error.empty()) progress << ", ERROR " << t.error;
    if (t.success && t.present) progress << ", error " << t.error_mm << " mm";
    progress << (t.success ? "" : "  FAIL") << " (" << trial_wall << " s)\n";
    summary.runs.push_back(std::move(t));
  }
  summary.trials = s.trials;
  summary.success_rate /= s.trials;
  for (double v : views) summary.views_mean += v / s.trials;
  summary.views_max = views.empty() ? 0 : *std::max_element(views.begin(), views.end());
  summary.error_mm_median = Quantile(errors, 0.5);
  summary.error_mm_p95 = Quantile(errors, 0.95);
  summary.wall_s_per_trial = wall / s.trials;
  return summary;
}

std::string FormatDetectionSummary(const DetectionSummary& r, const DetectionScenario& s) {
  std::ostringstream os;
  os << s.name << ": " << r.trials << " trials (" << r.present << " with the " << s.target << "), " << s.width << "x"
     << s.height << ", sensor " << s.noise << ", seed " << s.seed << "\n";
  char line[160];
  auto row = [&](const char* name, double value) {
    std::snprintf(line, sizeof line, "  %-30s %10.3f\n", name, value);
    os << line;
  };
  row("success rate", r.success_rate);
  row("false positives", r.false_positives);
  row("missed targets", r.missed);
  row("trials ended by an error", r.trial_errors);
  row("views lost (frame, detector)", r.lost_views);
  row("views per trial, mean", r.views_mean);
  row("views per trial, worst", r.views_max);
  row("position error mm, median", r.error_mm_median);
  row("position error mm, p95", r.error_mm_p95);
  row("wall s per trial", r.wall_s_per_trial);
  return os.str();
}

nlohmann::json DetectionSummaryJson(const DetectionSummary& r, const DetectionScenario& s) {
  nlohmann::json runs = nlohmann::json::array();
  for (const DetectionTrial& t : r.runs) {
    nlohmann::json j = {{"index", t.index}, {"present", t.present}, {"views", t.views}, {"lost_views", t.lost_views},
                        {"detections", t.detections}, {"success", t.success}, {"messages", t.messages}};
    if (t.success && t.present) j["error_mm"] = t.error_mm;
    if (!t.error.empty()) j["error"] = t.error;
    runs.push_back(j);
  }
  return {{"schema_version", 1}, {"git_revision", kGitRevision}, {"scenario", s.name}, {"target", s.target},
          {"seed", s.seed}, {"trials", r.trials}, {"present_trials", r.present}, {"success_rate", r.success_rate},
          {"false_positives", r.false_positives}, {"missed", r.missed}, {"trial_errors", r.trial_errors},
          {"lost_views", r.lost_views}, {"views_mean", r.views_mean}, {"views_max", r.views_max},
          {"error_mm_median", r.error_mm_median}, {"error_mm_p95", r.error_mm_p95},
          {"wall_s_per_trial", r.wall_s_per_trial}, {"runs", runs}};
}

}  // namespace seeksim::scenarios
