#include "scenarios/trials/green_box_episode.h"

#include <cstdio>
#include <filesystem>

#include "scenarios/setup/green_box_layout.h"
#include "scenarios/trials/green_box_trial_json.h"
#include "sim/check.h"
#include "sim/files.h"
#include "sim/simulation_error.h"

namespace seeksim::scenarios {

GreenBoxEpisode::GreenBoxEpisode(const GreenBoxTrialOptions& o, GreenBoxScene& scene, const detector::fusion::FusionDetector* detector,
                                 RegionJudge* judge, const planner::SearchPolicy& policy, int index, std::uint64_t seed)
    : options_(o), scene_(scene), start_(std::chrono::steady_clock::now()) {
  std::mt19937_64 rng(seed);
  trial_.index = index;
  trial_.seed = seed;
  trial_.present = std::uniform_real_distribution<double>(0, 1)(rng) >= o.absent_rate;
  search_options_ = o.search;
  search_options_.seed = seed;
  ViewOptions view = o.view;
  view.seed = seed;
  try {
    trial_.layout = SetUpGreenBoxTrial(scene_, o, index, trial_.present, rng);
    trial_.truth = trial_.layout.box;
    trial_.luminosity = trial_.layout.luminosity;
    view.light_scale *= trial_.luminosity;
  } catch (const sim::SimulationError& e) {
    // The layout could not be made: an outcome of this trial, recorded with its reason (and its layout
    // so far); the other trials go on.
    trial_.error = e.what();
  }
  analyzer_ = std::make_unique<ArmRegionAnalyzer>(*scene_.world, *scene_.arm, *scene_.renderer, detector, o.search.workspace.floor_z, view);
  analyzer_->set_judge(judge);
  search_ = std::make_unique<planner::SearchEpisode>(policy.Start(*analyzer_, search_options_));
}

void GreenBoxEpisode::Act(const planner::SearchAction& action) {
  SEEKSIM_THROW_UNLESS(!done(), "green_box trial " << trial_.index << ": the search has ended ("
                                                    << (error().empty() ? search_->result().message : error()) << ")");
  try {
    search_->Act(action);
  } catch (const sim::SimulationError& e) {
    // The simulation went unstable: the trial's outcome, with its reason.
    trial_.error = e.what();
  }
}

void GreenBoxEpisode::Drive(planner::SearchPolicy& policy) {
  while (!done()) Act(policy.Choose(*search_));
}

TrialOutcome GreenBoxEpisode::Finish() {
  SEEKSIM_THROW_UNLESS(done(), "green_box trial " << trial_.index << ": Finish before the search has ended");
  SEEKSIM_THROW_UNLESS(!finished_, "green_box trial " << trial_.index << ": finished twice");
  finished_ = true;
  if (trial_.error.empty()) {
    trial_.result = search_->result();
  } else {
    trial_.result = planner::SearchResult{};
    trial_.result.message = trial_.error;
  }
  trial_.detection_s = analyzer_->detection_seconds();
  trial_.settled_early = analyzer_->settled_early();
  ScoreGreenBoxTrial(trial_, scene_.BoxCentre(), scene_.BoxYaw(), options_.success_error_mm);
  trial_.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (!options_.out_dir.empty()) {
    std::filesystem::create_directories(options_.out_dir);
    char file[64];
    std::snprintf(file, sizeof file, "trial_%04d.json", trial_.index);
    nlohmann::json j = TrialJson(trial_);
    j["seed"] = trial_.seed;
    sim::WriteTextAtomically(j.dump(2) + "\n", (std::filesystem::path(options_.out_dir) / file).string());
  }
  TrialOutcome outcome = GreenBoxOutcome(trial_);
  outcome.record = trial_;
  return outcome;
}

}  // namespace seeksim::scenarios
