#pragma once
// One green-box trial a look at a time: the trial's draws from its seed (the
// box there or not, the layout, the sensor noise), the ST12, renderer and
// fusion detector behind the search's RegionAnalyzer, the search episode
// (planner/search_episode.h) that a policy acts on, and the scoring against
// ground truth once the search has ended. GreenBoxExperiment's trials run
// their policy through it; the Python environment (GreenBoxSearchEnv) lets
// its agent act instead.

#include <chrono>
#include <cstdint>
#include <memory>
#include <random>
#include <string>

#include "detector/fusion/fusion_detector.h"
#include "planner/region_search.h"
#include "scenarios/experiments/experiment.h"
#include "scenarios/experiments/green_box_scenario.h"
#include "scenarios/setup/green_box_setup.h"
#include "scenarios/trials/arm_region_analyzer.h"
#include "scenarios/trials/green_box_trials.h"

namespace seeksim::scenarios {

class GreenBoxEpisode {
 public:
  // Lays trial `index` out from `seed` and starts `policy`'s episode (its layout of regions). A
  // sim::SimulationError while laying it out ends the trial at once (error()). Every look is judged by
  // `judge` where given (a user's detector), else by the fusion `detector`. The scene, detectors and
  // options must outlive the episode.
  GreenBoxEpisode(const GreenBoxTrialOptions& options, GreenBoxScene& scene, const detector::fusion::FusionDetector* detector,
                  RegionJudge* judge, const planner::SearchPolicy& policy, int index, std::uint64_t seed);
  GreenBoxEpisode(const GreenBoxEpisode&) = delete;
  GreenBoxEpisode& operator=(const GreenBoxEpisode&) = delete;

  // The search so far: its open regions, its latest look, its result.
  const planner::SearchEpisode& search() const { return *search_; }
  // The latest snapshot as the sensor gave it (no labels), null before the first look.
  const sim::SensorFrame* last_frame() const { return analyzer_->last_frame(); }
  // Whether the search has ended (or the trial failed).
  bool done() const { return !trial_.error.empty() || search_->done(); }
  // The trial's error (a simulation that went unstable, an unreachable layout), empty when none.
  const std::string& error() const { return trial_.error; }
  // Acts on the search (throws when done). A sim::SimulationError ends the trial with that error;
  // other exceptions escape.
  void Act(const planner::SearchAction& action);
  // Runs `policy` until the search ends.
  void Drive(planner::SearchPolicy& policy);
  // Once done: the trial scored against ground truth, its JSON into options.out_dir when set.
  TrialOutcome Finish();

 private:
  const GreenBoxTrialOptions& options_;
  GreenBoxScene& scene_;
  std::chrono::steady_clock::time_point start_;
  GreenBoxTrial trial_;
  planner::SearchOptions search_options_;
  std::unique_ptr<ArmRegionAnalyzer> analyzer_;
  std::unique_ptr<planner::SearchEpisode> search_;
  bool finished_ = false;
};

}  // namespace seeksim::scenarios
