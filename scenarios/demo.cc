#include "scenarios/demo.h"

#include <filesystem>

#include "scenarios/green_box_training.h"
#include "scenarios/green_box_trials.h"
#include "scenarios/render_command.h"
#include "scenarios/roc.h"
#include "scenarios/scene_catalog.h"
#include "sim/world.h"

namespace seeksim::scenarios {

int RunDemo(const DemoOptions& options, std::ostream& log) {
  const std::string& out = options.out;
  const std::uint64_t seed = options.seed;
  int written = 0;
  for (const SceneInfo& scene : ShippedScenes()) {
    const sim::World world = sim::World::FromFile(scene.path);
    for (const std::string& camera : world.camera_names()) {
      RenderRequest request;
      request.scene = scene.name;
      request.camera = camera;
      request.seed = seed;
      request.previews = true;
      request.out = (std::filesystem::path(out) / scene.name / camera).string();
      const RenderReport report = RenderToDirectory(request);
      log << scene.name << " / " << camera << " (" << report.noise << "): " << request.out
          << "/rgb.png\n";
      ++written;
    }
  }
  log << "rendered " << written << " frames under " << out << "/\n\n";

  // The closed loop: train once, then search.
  const std::string model_dir = (std::filesystem::path(out) / "green_box_model").string();
  if (!std::filesystem::exists(model_dir + "/model.json")) {
    log << "training the green-box detector in simulation (seeksim train-cpt) ...\n";
    GreenBoxTrainingOptions train;
    train.seed = seed;
    TrainGreenBox(train, log).model.Save(model_dir);
  }
  GreenBoxTrialOptions trials;
  trials.trials = options.trials;
  trials.seed = seed;
  trials.absent_rate = 1.0 / 3.0;
  trials.model_dir = model_dir;
  trials.out_dir = (std::filesystem::path(out) / "green_box_run").string();
  log << "closed-loop green-box search, " << trials.trials << " trials:\n";
  const GreenBoxSummary summary = RunGreenBoxTrials(trials, log);
  log << "\nscorecard\n" << FormatSummary(summary, trials) << "  per-trial JSON: " << trials.out_dir << "/\n";
  if (summary.present > 0 && summary.present < summary.trials) {
    WriteRocCsv(ComputeRoc(summary.runs), trials.out_dir + "/roc.csv");
    PlotRoc(trials.out_dir + "/roc.csv", trials.out_dir + "/roc.png");
    log << "  ROC: " << trials.out_dir << "/roc.png\n";
  }
  log << "  drawer detection (seed 000): not part of the demo until its issue lands\n";
  return written;
}

}  // namespace seeksim::scenarios
