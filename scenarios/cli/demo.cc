#include "scenarios/cli/demo.h"

#include <filesystem>

#include "detector/graph/target_detector.h"
#include "scenarios/cli/detect_command.h"
#include "scenarios/setup/target_dataset.h"
#include "scenarios/trials/target_scoring.h"
#include "sim/frame_io.h"
#include "scenarios/training/green_box_training.h"
#include "scenarios/interaction/interaction_session.h"
#include "scenarios/trials/green_box_experiment.h"
#include "scenarios/cli/render_command.h"
#include "scenarios/experiments/scene_catalog.h"
#include "sim/world.h"

namespace seeksim::scenarios {

namespace {

// Every shipped scene from each of its cameras, with its sensor model and previews; the frame count.
int RenderEveryScene(const std::string& out, std::uint64_t seed, std::ostream& log) {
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
      log << scene.name << " / " << camera << " (" << report.noise << "): " << request.out << "/rgb.png\n";
      ++written;
    }
  }
  log << "rendered " << written << " frames under " << out << "/\n\n";
  return written;
}

// The closed loop of seed 001: train once (a model already there is reused), then search.
void SearchForTheGreenBox(const DemoOptions& options, std::ostream& log) {
  const std::string model_dir = (std::filesystem::path(options.out) / "green_box_model").string();
  if (!std::filesystem::exists(model_dir + "/model.json")) {
    log << "training the green-box detector in simulation (seeksim train-cpt) ...\n";
    GreenBoxTrainingOptions train;
    train.seed = options.seed;
    train.samples_per_class = 1000;  // about 2 minutes on 2 cores; `seeksim run` trains the full 3000 once per build
    TrainGreenBox(train, log).model.Save(model_dir);
  }
  // The shipped scenario in the paper's conditions (colour camera, three luminosities, arm pose error).
  GreenBoxTrialOptions trials = LoadGreenBoxScenario("st12_green_box");
  trials.trials = options.trials;
  trials.seed = options.seed;
  trials.absent_rate = 1.0 / 3.0;
  trials.model_dir = model_dir;
  trials.out_dir = (std::filesystem::path(options.out) / "green_box_run").string();
  log << "closed-loop green-box search, " << trials.trials << " trials:\n";
  GreenBoxExperiment experiment(trials);
  const Experiment::Report run = experiment.Run(log);
  log << "\nscorecard\n" << run.table << "  per-trial JSON: " << trials.out_dir << "/\n";
}

// Seed 000: `target` from the Baxter's wrist camera on seeded frames with and without it, scored against
// ground truth; overlays (surfaces, matches, detections) as PNGs.
void DetectOnSeededFrames(const std::string& target, const DemoOptions& options, std::ostream& log) {
  const detector::graph::TargetDetector detector = detector::graph::TargetDetector::Load(target);
  const std::filesystem::path dir = std::filesystem::path(options.out) / (target + "_detection");
  std::filesystem::create_directories(dir);
  TargetDatasetOptions data;
  data.target = target;
  data.seed = options.seed;
  data.targets = 4;
  data.backgrounds = 2;
  log << "\n" << target << " detection (seed 000), " << data.targets << " target and " << data.backgrounds
      << " background frames:\n";
  int correct = 0;
  TargetScore score;
  data.on_frame = [&](int i, const sim::RgbdFrame& frame, const LabelledGraph& item) {
    const detector::graph::GraphDetections found = detector.Detect(item.graph);
    const int before = score.tp;
    const size_t errors = score.position_mm.size();
    ScoreFrame(found, item.truth, score);  // scoring only
    const bool ok = item.truth.present ? score.tp > before && found.count() == 1 : found.count() == 0;
    correct += ok;
    const std::string png = (dir / ("frame_" + std::to_string(i) + ".png")).string();
    sim::WriteImageAtomically(DrawDetections(frame, item.graph, found), png);
    log << "  frame " << i << ": " << (item.truth.present ? "target" : "background") << ", " << found.count() << " detected";
    if (score.position_mm.size() > errors) log << ", error " << score.position_mm.back() << " mm";
    log << (ok ? "" : "  MISS") << "  " << png << "\n";
  };
  GenerateTargetFrames(data, log);
  log << "  " << target << " detection correct in " << correct << " of " << data.targets + data.backgrounds << " frames\n";
}

}  // namespace

int RunDemo(const DemoOptions& options, std::ostream& log) {
  const int written = RenderEveryScene(options.out, options.seed, log);
  SearchForTheGreenBox(options, log);
  for (const std::string& target : TargetSceneNames()) DetectOnSeededFrames(target, options, log);
  // Seed 000 section VII: the scripted heat-the-mug session, with the feedback view as PNGs and an MP4.
  InteractionRunOptions interaction;
  interaction.out = (std::filesystem::path(options.out) / "interaction").string();
  log << "\npointing interaction (seed 000 VII), scenario pointing_heat_mug:\n";
  const InteractionResult session = RunInteraction(InteractionScenario::Load("pointing_heat_mug"), interaction, log);
  log << FormatInteraction(session) << "  feedback view: " << interaction.out << "/feedback.mp4, frames/\n";
  return written;
}

}  // namespace seeksim::scenarios
