#include "scenarios/demo.h"

#include <filesystem>

#include "detector/graph/drawer_detection.h"
#include "scenarios/target_dataset.h"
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

  // Seed 000: the handle drawer from the Baxter's wrist camera, seeded frames with and without it.
  TargetDatasetOptions drawer;
  drawer.seed = seed;
  drawer.targets = 4;
  drawer.backgrounds = 2;
  log << "\ndrawer detection (seed 000), " << drawer.targets << " drawer and " << drawer.backgrounds
      << " background frames:\n";
  const std::vector<LabelledGraph> frames = GenerateTargetFrames(drawer, log);
  const detector::graph::TargetTemplates target =
      detector::graph::TargetTemplates::Load(detector::graph::ShippedTemplatePath("handle_drawer"));
  int correct = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    const LabelledGraph& f = frames[i];
    const auto match = detector::graph::MatchTemplates(target, f.graph, detector::graph::FileOrder(target));
    const auto drawers = detector::graph::DescribeDrawers(target, f.graph, match);
    // Scoring only: a detection counts within 5 cm of the true top centre.
    const bool found = !drawers.empty() && f.truth.present &&
                       (drawers.front().X_BD.translation() - f.truth.drawer.top_centre_B).norm() < 0.05;
    const bool ok = f.truth.present ? found : drawers.empty();
    correct += ok;
    log << "  frame " << i << ": " << (f.truth.present ? "drawer" : "background") << ", " << drawers.size()
        << " detected";
    if (found) log << ", top centre error " << 1000 * (drawers.front().X_BD.translation() - f.truth.drawer.top_centre_B).norm() << " mm";
    log << (ok ? "" : "  MISS") << "\n";
  }
  log << "  drawer detection correct in " << correct << " of " << frames.size() << " frames\n";
  return written;
}

}  // namespace seeksim::scenarios
