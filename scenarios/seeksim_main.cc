// The seeksim command line. Every verb turns seeksim::Error (bad input) into
// one line on stderr and exit status 1; usage errors are reported by CLI11
// with its own non-zero status.

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <sstream>

#include "scenarios/build_info.h"
#include "scenarios/bop_dataset.h"
#include "scenarios/bop_reader.h"
#include "scenarios/dataset_training.h"
#include "scenarios/dataset_generation.h"
#include "scenarios/demo.h"
#include "scenarios/detect_benchmark.h"
#include "scenarios/detect_command.h"
#include "scenarios/detection_scenario.h"
#include "scenarios/detection_trials.h"
#include "scenarios/generate_benchmark.h"
#include "scenarios/green_box_scenario.h"
#include "scenarios/green_box_training.h"
#include "scenarios/interact_benchmark.h"
#include "scenarios/interaction_scenario.h"
#include "scenarios/interaction_session.h"
#include "scenarios/green_box_trials.h"
#include "scenarios/report.h"
#include "scenarios/robustness.h"
#include "scenarios/roc.h"
#include "scenarios/scenario_file.h"
#include "scenarios/search_benchmark.h"
#include "scenarios/table3.h"
#include "scenarios/tuning.h"
#include "scenarios/worker_processes.h"
#include "scenarios/render_benchmark.h"
#include "scenarios/render_command.h"
#include "scenarios/scene_catalog.h"
#include "sim/check.h"
#include "sim/frame_io.h"
#include "sim/sensor_noise.h"
#include "sim/world.h"

namespace {

using namespace seeksim::scenarios;

void WriteJson(const nlohmann::json& json, const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  seeksim::sim::WriteTextAtomically(json.dump(2) + "\n", path);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"seeksim: simulation-in-the-loop testbed for task-specific robot perception"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(kVersion) + " (" + kGitRevision + ")");

  RenderRequest render;
  CLI::App* render_cmd = app.add_subcommand("render", "render one camera of a scene to RGB-D files");
  render_cmd->add_option("--scene", render.scene, "shipped scene name or MJCF file")->required();
  render_cmd->add_option("--camera", render.camera, "MJCF camera (default: the scene's robot camera)");
  render_cmd->add_option("--width", render.width, "image width")->check(CLI::Range(1, 100000));
  render_cmd->add_option("--height", render.height, "image height")->check(CLI::Range(1, 100000));
  render_cmd->add_option("--seed", render.seed, "seed of the sensor noise");
  render_cmd->add_option("--noise", render.noise, "sensor model (default: the scene's; bare files: none)")
      ->check(CLI::IsMember({"none", "xtion"}));
  render_cmd->add_option("--out", render.out, "output directory")->required();
  render_cmd->add_flag("--preview", render.previews, "also write depth_preview.png and labels_preview.png");

  DetectRequest detect;
  std::string detect_json;
  CLI::App* detect_cmd = app.add_subcommand("detect", "seed 000 graph detection on one robot-camera frame of a scene");
  detect_cmd->add_option("--scene", detect.scene, "shipped scene name or MJCF file");
  detect_cmd->add_option("--target", detect.target, "template name or YAML file (default: the scene's target)");
  detect_cmd->add_option("--order", detect.order_file, "check order JSON (seeksim table3 --orders-out)");
  detect_cmd->add_option("--seed", detect.seed, "seed of the sensor noise");
  detect_cmd->add_option("--noise", detect.noise, "sensor model (default: the scene's)")->check(CLI::IsMember({"none", "xtion"}));
  detect_cmd->add_option("--width", detect.width)->check(CLI::Range(1, 100000));
  detect_cmd->add_option("--height", detect.height)->check(CLI::Range(1, 100000));
  detect_cmd->add_option("--out", detect.out, "directory for rgb.png, overlay.png, detections.json");
  detect_cmd->add_option("--json", detect_json, "write the detections as JSON");

  CLI::App* bench_cmd = app.add_subcommand("bench", "benchmarks");
  bench_cmd->require_subcommand(1);
  RenderBenchmarkOptions bench;
  std::string bench_json;
  InteractBenchmarkOptions bench_interact_options;
  std::string bench_interact_json;
  CLI::App* bench_interact = bench_cmd->add_subcommand("interact", "detection plus interaction rate beside the bare render rate");
  bench_interact->add_option("--scenario", bench_interact_options.scenario, "shipped scenario name or YAML file");
  bench_interact->add_option("--width", bench_interact_options.width)->check(CLI::Range(16, 4096));
  bench_interact->add_option("--height", bench_interact_options.height)->check(CLI::Range(16, 4096));
  bench_interact->add_option("--json", bench_interact_json, "write fps, render_fps, ratio, goal_met as JSON");
  CLI::App* bench_render = bench_cmd->add_subcommand("render", "bare render vs full RGB-D frame");
  bench_render->add_option("--width", bench.width)->check(CLI::Range(1, 100000));
  bench_render->add_option("--height", bench.height)->check(CLI::Range(1, 100000));
  bench_render->add_option("--frames", bench.frames, "timed frames per scene")->check(CLI::Range(1, 100000));
  bench_render->add_option("--scene", bench.scenes, "scenes (default: all shipped)");
  bench_render->add_option("--json", bench_json, "write the figures as JSON");

  DetectBenchmarkOptions bench_detect_options;
  std::string bench_detect_json;
  CLI::App* bench_detect = bench_cmd->add_subcommand("detect", "whole graph detection beside the bare segmentation");
  bench_detect->add_option("--frames", bench_detect_options.frames)->check(CLI::Range(1, 100000));
  bench_detect->add_option("--width", bench_detect_options.width)->check(CLI::Range(1, 100000));
  bench_detect->add_option("--height", bench_detect_options.height)->check(CLI::Range(1, 100000));
  bench_detect->add_option("--json", bench_detect_json, "write detect_ms and segment_ms as JSON");
  bench_detect->add_option("--order", bench_detect_options.order_file, "check order JSON (seeksim table3 --orders-out)");
  bench_detect->add_option("--target", bench_detect_options.target, "handle_drawer | pointing_hand")
      ->check(CLI::IsMember({"handle_drawer", "pointing_hand"}));
  bench_detect->add_option("--method", bench_detect_options.method, "plane segmentation: pcl | opencv")
      ->check(CLI::IsMember({"pcl", "opencv"}));

  GenerateBenchmarkOptions bench_gen;
  std::string bench_gen_json;
  CLI::App* bench_generate = bench_cmd->add_subcommand("generate", "dataset fps with 1 and 2 workers beside the bare render rate");
  bench_generate->add_option("--frames", bench_gen.frames)->check(CLI::Range(4, 100000));
  bench_generate->add_option("--width", bench_gen.width)->check(CLI::Range(16, 1280));
  bench_generate->add_option("--height", bench_gen.height)->check(CLI::Range(16, 960));
  bench_generate->add_option("--json", bench_gen_json, "write the figures as JSON (headline ratio: 1 worker / bare)");
  SweepPointBenchmarkOptions bench_sweep;
  std::string bench_sweep_json;
  CLI::App* bench_sweep_cmd = bench_cmd->add_subcommand("sweep-point", "one 100-trial green-box sweep point against 1 minute");
  bench_sweep_cmd->add_option("--trials", bench_sweep.trials)->check(CLI::Range(1, 100000));
  bench_sweep_cmd->add_option("--model", bench_sweep.model_dir, "trained detector (default: the scenario's)");
  bench_sweep_cmd->add_option("--json", bench_sweep_json, "write the figures as JSON");

  GreenBoxTrialOptions bench_trials;
  std::string bench_search_json;
  CLI::App* bench_search = bench_cmd->add_subcommand("search", "green-box search goals against the lawnmower baseline");
  bench_search->add_option("--trials", bench_trials.trials)->check(CLI::Range(1, 100000));
  bench_search->add_option("--seed", bench_trials.seed);
  bench_search->add_option("--absent-rate", bench_trials.absent_rate)->check(CLI::Range(0.0, 1.0));
  bench_search->add_option("--model", bench_trials.model_dir, "trained detector");
  bench_search->add_option("--json", bench_search_json, "write the figures as JSON (headline: ratio)");

  Table3Options table3;
  std::string table3_json;
  CLI::App* table3_cmd = app.add_subcommand("table3", "seed 000 Table III: checking orders for the handle drawer and the pointing hand");
  table3_cmd->add_option("--target", table3.targets, "targets (default: handle_drawer pointing_hand)")
      ->check(CLI::IsMember({"handle_drawer", "pointing_hand"}));
  table3_cmd->add_option("--seed", table3.seed);
  table3_cmd->add_option("--train", table3.train_targets, "training frames with the target")->check(CLI::Range(1, 10000));
  table3_cmd->add_option("--test", table3.test_targets, "test frames with the target")->check(CLI::Range(1, 10000));
  table3_cmd->add_option("--backgrounds", table3.backgrounds, "background frames, half train, half test")
      ->check(CLI::Range(0, 10000));
  table3_cmd->add_option("--random-orders", table3.random_orders)->check(CLI::Range(1, 100000));
  table3_cmd->add_option("--random-measured", table3.random_measured, "random orders timed for real")->check(CLI::Range(1, 100000));
  table3_cmd->add_option("--orders-out", table3.orders_out, "directory for the learned orders (JSON)");
  table3_cmd->add_option("--json", table3_json, "write the figures as JSON");

  DemoOptions demo;
  std::string interact_scenario = "pointing_heat_mug", interact_json;
  InteractionRunOptions interact;
  bool interact_no_frames = false, interact_no_video = false;
  CLI::App* interact_cmd = app.add_subcommand("interact", "a scripted pointing session (seed 000 VII) in closed loop");
  interact_cmd->add_option("--scenario", interact_scenario, "shipped scenario name or YAML file");
  interact_cmd->add_option("--out", interact.out, "directory for frames/, feedback.mp4 and session.json");
  interact_cmd->add_option("--width", interact.width, "override the scenario's image width")->check(CLI::Range(16, 4096));
  interact_cmd->add_option("--height", interact.height, "override the scenario's image height")->check(CLI::Range(16, 4096));
  interact_cmd->add_flag("--no-frames", interact_no_frames, "do not write the PNG sequence");
  interact_cmd->add_flag("--no-video", interact_no_video, "do not write the MP4");
  interact_cmd->add_option("--json", interact_json, "write command, command_time_s, expected_time_s, states, fps as JSON");

  CLI::App* demo_cmd = app.add_subcommand("demo", "render every scene, then train and run the green-box search");
  demo_cmd->add_option("--out", demo.out, "output directory");
  demo_cmd->add_option("--seed", demo.seed, "seed of sensor noise, training and trials");
  demo_cmd->add_option("--trials", demo.trials, "closed-loop trials")->check(CLI::Range(1, 100000));

  CLI::App* scenes_cmd = app.add_subcommand("scenes", "list the shipped scenes and their cameras");

  GreenBoxTrialOptions trials;
  std::string run_scenario, run_json;
  CLI::App* run_cmd = app.add_subcommand("run", "closed-loop trials of a green_box or detection scenario");
  run_cmd->add_option("scenario", run_scenario, "shipped scenario name (st12_green_box, drawer_detection, ...) or YAML file")
      ->required();
  run_cmd->add_option("--trials", trials.trials)->check(CLI::Range(1, 100000));
  run_cmd->add_option("--seed", trials.seed);
  run_cmd->add_option("--absent-rate", trials.absent_rate, "fraction of trials without the box")->check(CLI::Range(0.0, 1.0));
  run_cmd->add_option("--policy", trials.policy, "best-first | lawnmower | random")
      ->check(CLI::IsMember({"best-first", "lawnmower", "random"}));
  run_cmd->add_option("--model", trials.model_dir, "trained detector (seeksim train-cpt --out)");
  run_cmd->add_option("--out", trials.out_dir, "directory for per-trial JSON");
  run_cmd->add_option("--max-depth", trials.search.max_depth, "MAXDEPTH")->check(CLI::Range(1, 6));
  run_cmd->add_option("--max-prob", trials.search.max_prob, "MaxProbValue");
  run_cmd->add_option("--min-prob", trials.search.min_prob, "MinProbValue");
  run_cmd->add_option("--max-snapshots", trials.search.max_snapshots, "snapshot budget")->check(CLI::Range(1, 100000));
  run_cmd->add_option("--width", trials.view.width)->check(CLI::Range(1, 100000));
  run_cmd->add_option("--height", trials.view.height)->check(CLI::Range(1, 100000));
  run_cmd->add_option("--json", run_json, "write the summary as JSON");
  double pose_error_mm = 0, pose_error_deg = 0;
  run_cmd->add_option("--pose-error-mm", pose_error_mm, "injected arm pose error, per-axis sigma (mm)")
      ->check(CLI::Range(0.0, 1000.0));
  run_cmd->add_option("--pose-error-deg", pose_error_deg, "injected arm pose error, per-axis sigma (deg)")
      ->check(CLI::Range(0.0, 90.0));
  std::string run_noise = "none";
  run_cmd->add_option("--noise", run_noise, "sensor model of the hand camera")->check(CLI::IsMember({"none", "xtion"}));

  RobustnessOptions robust;
  std::vector<std::string> robust_faults;
  std::string robust_json, robust_out = "out/robustness";
  CLI::App* robust_cmd = app.add_subcommand("robustness", "success, snapshots and error per level of injected faults");
  robust_cmd->add_option("--scenario", robust.scenario, "green_box or detection scenario (name or YAML file)")->required();
  robust_cmd->add_option("--fault", robust_faults, "NAME=LEVELS, mild to severe (a,b,c | lo:hi[:step]); repeatable")
      ->required();
  robust_cmd->add_option("--trials", robust.trials, "trials per level (default: the scenario's)")->check(CLI::Range(1, 100000));
  robust_cmd->add_option("--model", robust.model_dir, "trained green-box detector (default: the scenario's)");
  robust_cmd->add_option("--out", robust_out, "directory for robustness.png");
  robust_cmd->add_option("--json", robust_json, "write the levels as JSON");

  GenerateOptions gen;
  std::string gen_shard = "0/1", gen_json;
  CLI::App* gen_cmd = app.add_subcommand("generate", "render a labelled dataset of a scenario in the BOP layout");
  gen_cmd->add_option("--scenario", gen.scenario, "green_box or detection scenario (name or YAML file)")->required();
  gen_cmd->add_option("--frames", gen.frames, "frames in the whole dataset")->check(CLI::Range(1, 10000000));
  gen_cmd->add_option("--out", gen.out, "dataset directory (rerun with the same arguments to resume)")->required();
  gen_cmd->add_option("--shard", gen_shard, "I/N: this process renders frames i with i % N == I (seeksim merge joins them)");
  gen_cmd->add_option("--workers", gen.workers, "local worker processes, merged at the end")->check(CLI::Range(1, 64));
  gen_cmd->add_option("--seed", gen.seed, "seed (default: the scenario's)");
  gen_cmd->add_option("--width", gen.width, "override the scenario's image width")->check(CLI::Range(16, 1280));
  gen_cmd->add_option("--height", gen.height, "override the scenario's image height")->check(CLI::Range(16, 960));
  gen_cmd->add_flag("--pcd", gen.pcd, "also write each frame's cloud (cloud/NNNNNN.pcd)");
  gen_cmd->add_option("--json", gen_json, "write frames, rendered, wall_s, fps as JSON");
  gen_cmd->add_flag("--quiet", gen.quiet, "no progress line");

  std::string merge_out;
  std::vector<std::string> merge_shards;
  CLI::App* merge_cmd = app.add_subcommand("merge", "join the shard outputs of seeksim generate --shard I/N");
  merge_cmd->add_option("--out", merge_out, "merged dataset directory (empty or new)")->required();
  merge_cmd->add_option("shards", merge_shards, "the N shard directories")->required();

  TuneOptions tune;
  std::vector<std::string> tune_params;
  std::string tune_out = "out/tune", tune_json, tune_shard = "0/1";
  CLI::App* tune_cmd = app.add_subcommand("tune", "grid over search parameters: CSV, Pareto front, recommended setting");
  tune_cmd->add_option("--scenario", tune.scenario, "green_box scenario (name or YAML file)")->required();
  tune_cmd->add_option("--param", tune_params, "NAME=VALUES (a,b,c | lo:hi[:step]): MAXDEPTH, MaxProbValue, MinProbValue, ...")
      ->required();
  tune_cmd->add_option("--trials", tune.trials, "trials per point (default: the scenario's)")->check(CLI::Range(1, 100000));
  tune_cmd->add_option("--model", tune.model_dir, "trained detector (default: the scenario's)");
  tune_cmd->add_option("--dataset", tune.dataset, "green_box dataset for the CPTs of detector cut-offs (colour_found, ...)");
  tune_cmd->add_option("--workers", tune.workers, "worker processes, each a share of the points")->check(CLI::Range(1, 64));
  tune_cmd->add_option("--out", tune_out, "directory for tune.csv");
  tune_cmd->add_option("--json", tune_json, "write the points, the front and the recommendation as JSON");
  tune_cmd->add_option("--shard", tune_shard, "I/N: run the points p with p % N == I (workers, Slurm array tasks)");
  tune_cmd->add_option("--shard-out", tune.shard_out, "write this shard's points here (JSON)");

  std::string order_train, order_test, order_target = "handle_drawer", order_policy = "greedy", order_out, order_json;
  CLI::App* order_cmd = app.add_subcommand("learn-order", "learn a constraint-checking order on a dataset's scene graphs");
  order_cmd->add_option("--dataset", order_train, "training dataset (seeksim generate of a detection scenario)")->required();
  order_cmd->add_option("--test", order_test, "a second dataset to replay the order on");
  order_cmd->add_option("--target", order_target, "handle_drawer | pointing_hand | template YAML");
  order_cmd->add_option("--policy", order_policy, "greedy (Algorithm 2) | sampling | optimal | random")
      ->check(CLI::IsMember({"greedy", "sampling", "optimal", "random"}));
  order_cmd->add_option("--out", order_out, "order JSON (with its provenance)")->required();
  order_cmd->add_option("--json", order_json, "write the figures as JSON");

  ReportOptions report_options;
  CLI::App* report_cmd = app.add_subcommand("report", "an HTML page with gnuplot plots of a run directory's outputs");
  report_cmd->add_option("run_dir", report_options.run_dir, "directory with trial_NNNN.json, tune.csv, table3.json, robustness.json")
      ->required();
  report_cmd->add_option("--paths", report_options.path_trials, "trials whose search path is drawn")->check(CLI::Range(0, 1000));

  GreenBoxTrainingOptions train;
  std::string train_out = "out/green_box_model", train_json;
  CLI::App* train_cmd = app.add_subcommand("train-cpt", "train the green-box detector and its CPTs in simulation");
  train_cmd->add_option("--seed", train.seed, "seed of the box placements");
  train_cmd->add_option("--placements", train.placements, "box placements per view and luminosity")
      ->check(CLI::Range(1, 1000));
  train_cmd->add_option("--width", train.width)->check(CLI::Range(1, 100000));
  train_cmd->add_option("--height", train.height)->check(CLI::Range(1, 100000));
  train_cmd->add_option("--out", train_out, "model directory (model.json, template_*.png)");
  train_cmd->add_option("--json", train_json, "write the CPT counts as JSON");
  std::string train_dataset, train_base = "out/green_box_model";
  train_cmd->add_option("--dataset", train_dataset, "count the CPTs over a green_box dataset (seeksim generate) instead");
  train_cmd->add_option("--base-model", train_base, "with --dataset: the model whose colour, background and templates are kept");

  CLI11_PARSE(app, argc, argv);
  try {
    if (render_cmd->parsed()) {
      const RenderReport r = RenderToDirectory(render);
      std::cout << "rendered " << r.scene_path << " camera " << r.camera << " (" << render.width << "x"
                << render.height << ", noise " << r.noise << ", seed " << render.seed << ", "
                << r.gl << ")\n"
                << "  " << r.files.rgb << "\n  " << r.files.depth << "\n  " << r.files.labels << "\n  "
                << r.files.cloud << "\n  " << r.files.camera << "\n  " << r.ground_truth << "\n"
                << "  valid depth pixels: " << r.valid_depth_pixels << "\n";
      if (render.previews) std::cout << "  previews: depth_preview.png, labels_preview.png\n";
    } else if (detect_cmd->parsed()) {
      const DetectReport r = RunDetect(detect);
      std::cout << r.table;
      if (!detect.out.empty()) std::cout << "wrote " << detect.out << "/overlay.png, detections.json\n";
      if (!detect_json.empty()) {
        WriteJson(r.json, detect_json);
        std::cout << "wrote " << detect_json << "\n";
      }
    } else if (bench_render->parsed()) {
      const RenderBenchmarkResult result = RunRenderBenchmark(bench);
      std::cout << FormatTable(result);
      if (!bench_json.empty()) {
        WriteJson(ToJson(result), bench_json);
        std::cout << "wrote " << bench_json << "\n";
      }
    } else if (table3_cmd->parsed()) {
      std::vector<Table3Row> rows;
      for (const std::string& target : table3.targets) rows.push_back(RunTable3(target, table3, std::cout));
      std::cout << "\n" << FormatTable3(rows);
      if (!table3_json.empty()) {
        WriteJson(Table3Json(rows, table3), table3_json);
        std::cout << "wrote " << table3_json << "\n";
      }
    } else if (bench_detect->parsed()) {
      const DetectBenchmarkResult r = RunDetectBenchmark(bench_detect_options);
      std::cout << FormatDetectBenchmark(r, bench_detect_options);
      if (!bench_detect_json.empty()) {
        WriteJson(DetectBenchmarkJson(r, bench_detect_options), bench_detect_json);
        std::cout << "wrote " << bench_detect_json << "\n";
      }
    } else if (bench_search->parsed()) {
      std::ostringstream quiet;
      const SearchBenchmarkResult r = RunSearchBenchmark(bench_trials, quiet);
      std::cout << "green-box search, " << bench_trials.trials << " seeded trials (seed " << bench_trials.seed
                << ", absent rate " << bench_trials.absent_rate << "), both policies on the same trials\n"
                << FormatSearchBenchmark(r);
      if (!bench_search_json.empty()) {
        nlohmann::json j = SearchBenchmarkJson(r, bench_trials);
        j["git_revision"] = kGitRevision;
        WriteJson(j, bench_search_json);
        std::cout << "wrote " << bench_search_json << "\n";
      }
    } else if (bench_interact->parsed()) {
      const InteractBenchmarkResult r = RunInteractBenchmark(bench_interact_options);
      std::cout << FormatInteractBenchmark(r, bench_interact_options);
      if (!bench_interact_json.empty()) {
        WriteJson(InteractBenchmarkJson(r, bench_interact_options), bench_interact_json);
        std::cout << "wrote " << bench_interact_json << "\n";
      }
    } else if (interact_cmd->parsed()) {
      interact.write_frames = !interact_no_frames;
      interact.write_video = !interact_no_video;
      const InteractionResult r = RunInteraction(InteractionScenario::Load(interact_scenario), interact, std::cout);
      std::cout << "\n" << FormatInteraction(r);
      if (!interact.out.empty()) std::cout << "wrote " << interact.out << "/session.json, frames/, feedback.mp4\n";
      if (!interact_json.empty()) {
        WriteJson(InteractionJson(r), interact_json);
        std::cout << "wrote " << interact_json << "\n";
      }
      return r.passed ? 0 : 3;
    } else if (demo_cmd->parsed()) {
      RunDemo(demo, std::cout);
    } else if (train_cmd->parsed()) {
      const GreenBoxTrainingResult r = train_dataset.empty() ? TrainGreenBox(train, std::cout)
                                                             : TrainCptFromDataset(train_dataset, train_base, std::cout);
      r.model.Save(train_out);
      nlohmann::json provenance = {{"git_revision", kGitRevision}, {"version", kVersion}};
      if (train_dataset.empty()) {
        provenance["seed"] = train.seed;
        provenance["source"] = "rendered (seed 001 section 6 views)";
      } else {
        const seeksim::scenarios::BopReader dataset(train_dataset);
        provenance["seed"] = dataset.request().at("seed");
        provenance["source"] = "dataset";
        provenance["dataset"] = train_dataset;
        provenance["dataset_scenario"] = dataset.request().at("scenario");
        provenance["dataset_git_revision"] = dataset.request().at("git_revision");
        provenance["base_model"] = train_base;
      }
      seeksim::sim::WriteTextAtomically(provenance.dump(2) + "\n", train_out + "/provenance.json");
      std::cout << "\ntrained on " << r.images << " images (" << r.samples.size() << " region samples), seed "
                << provenance["seed"] << "\n\n"
                << FormatCptTables(r.model.cpt) << FormatScoreQuantiles(r.samples) << "model: " << train_out
                << "/model.json\n";
      if (!train_json.empty()) {
        nlohmann::json j = r.model.cpt.ToJson();
        j.update(provenance);
        j["images"] = r.images;
        j["samples"] = r.samples.size();
        j["git_revision"] = kGitRevision;
        WriteJson(j, train_json);
      }
    } else if (run_cmd->parsed() && OpenScenario(run_scenario).kind == "detection") {
      DetectionScenario d = LoadDetectionScenario(run_scenario);
      if (run_cmd->count("--trials")) d.trials = trials.trials;
      if (run_cmd->count("--seed")) d.seed = trials.seed;
      if (run_cmd->count("--absent-rate")) d.absent_rate = trials.absent_rate;
      if (run_cmd->count("--width")) d.width = trials.view.width;
      if (run_cmd->count("--height")) d.height = trials.view.height;
      if (run_cmd->count("--noise")) d.noise = run_noise;
      const DetectionSummary summary = RunDetectionTrials(d, std::cout);
      std::cout << "\n" << FormatDetectionSummary(summary, d);
      if (!run_json.empty()) {
        WriteJson(DetectionSummaryJson(summary, d), run_json);
        std::cout << "wrote " << run_json << "\n";
      }
    } else if (run_cmd->parsed()) {
      // The scenario file gives every field; the options given on the command line override it.
      GreenBoxTrialOptions o = LoadGreenBoxScenario(run_scenario);
      auto given = [&](const char* flag) { return run_cmd->count(flag) > 0; };
      if (given("--trials")) o.trials = trials.trials;
      if (given("--seed")) o.seed = trials.seed;
      if (given("--absent-rate")) o.absent_rate = trials.absent_rate;
      if (given("--policy")) o.policy = trials.policy;
      if (given("--model")) o.model_dir = trials.model_dir;
      if (given("--out")) o.out_dir = trials.out_dir;
      if (given("--max-depth")) o.search.max_depth = trials.search.max_depth;
      if (given("--max-prob")) o.search.max_prob = trials.search.max_prob;
      if (given("--min-prob")) o.search.min_prob = trials.search.min_prob;
      if (given("--max-snapshots")) o.search.max_snapshots = trials.search.max_snapshots;
      if (given("--width")) o.view.width = trials.view.width;
      if (given("--height")) o.view.height = trials.view.height;
      if (given("--noise")) o.view.noise = seeksim::sim::SensorNoiseOptions::FromName(run_noise);
      if (given("--pose-error-mm")) o.view.motion.pose_error_position = pose_error_mm / 1000;
      if (given("--pose-error-deg")) o.view.motion.pose_error_angle = pose_error_deg * M_PI / 180;
      trials = o;
      const GreenBoxSummary summary = RunGreenBoxTrials(trials, std::cout);
      std::cout << "\n" << FormatSummary(summary, trials);
      if (!run_json.empty()) {
        WriteJson(SummaryJson(summary, trials), run_json);
        std::cout << "wrote " << run_json << "\n";
      }
      if (!trials.out_dir.empty() && summary.present > 0 && summary.present < summary.trials) {
        const std::string csv = trials.out_dir + "/roc.csv", png = trials.out_dir + "/roc.png";
        WriteRocCsv(ComputeRoc(summary.runs), csv);
        PlotRoc(csv, png);
        std::cout << "ROC over MaxProbValue: " << csv << ", " << png << "\n";
      }
    } else if (bench_generate->parsed()) {
      const GenerateBenchmarkResult r = RunGenerateBenchmark(bench_gen);
      std::cout << FormatGenerateBenchmark(r);
      if (!bench_gen_json.empty()) WriteJson(GenerateBenchmarkJson(r), bench_gen_json);
    } else if (bench_sweep_cmd->parsed()) {
      const SweepPointBenchmarkResult r = RunSweepPointBenchmark(bench_sweep);
      std::cout << FormatSweepPointBenchmark(r);
      if (!bench_sweep_json.empty()) WriteJson(SweepPointBenchmarkJson(r), bench_sweep_json);
    } else if (gen_cmd->parsed()) {
      std::tie(gen.shard_index, gen.shard_count) = ParseShard(gen_shard);
      gen.terminal = isatty(STDERR_FILENO);
      const GenerateReport r = GenerateDataset(gen, std::cerr);
      char line[200];
      std::snprintf(line, sizeof line, "  %-24s %10d\n  %-24s %10d\n  %-24s %10.2f\n  %-24s %10.2f\n", "frames", r.frames,
                    "rendered by this run", r.rendered, "wall s", r.wall_s, "frames per second", r.fps);
      std::cout << gen.out << (r.already_complete ? ": already complete\n" : ":\n") << line;
      if (!gen_json.empty()) {
        WriteJson({{"schema_version", 1}, {"git_revision", kGitRevision}, {"scenario", gen.scenario}, {"out", gen.out},
                   {"shard", gen_shard}, {"workers", gen.workers}, {"frames", r.frames}, {"rendered", r.rendered},
                   {"wall_s", r.wall_s}, {"fps", r.fps}, {"already_complete", r.already_complete}},
                  gen_json);
      }
    } else if (merge_cmd->parsed()) {
      MergeBopDatasets(merge_shards, merge_out);
      std::cout << "merged " << merge_shards.size() << " shards into " << merge_out << "\n";
    } else if (order_cmd->parsed()) {
      const OrderFromDataset r = LearnOrderFromDataset(order_train, order_test, order_target, order_policy, order_out, std::cout);
      std::cout << r.target << ", " << r.policy << " order learned on " << r.train_frames << " frames:";
      for (const std::string& c : r.order) std::cout << " " << c;
      char line[256];
      std::snprintf(line, sizeof line, "\n  %-40s %10.4f ms/frame\n", "modelled cost on the training frames", r.train_ms_per_frame);
      std::cout << line;
      if (r.test_frames > 0) {
        std::snprintf(line, sizeof line, "  %-40s %10.4f ms/frame\n  %-40s %10.4f ms/frame  (ratio %.3f)\n",
                      "on the test frames", r.test_ms_per_frame, "file order on the test frames",
                      r.test_file_order_ms_per_frame,
                      r.test_file_order_ms_per_frame > 0 ? r.test_ms_per_frame / r.test_file_order_ms_per_frame : 0.0);
        std::cout << line;
      }
      std::cout << "wrote " << order_out << "\n";
      if (!order_json.empty()) {
        WriteJson({{"schema_version", 1}, {"git_revision", kGitRevision}, {"target", r.target}, {"policy", r.policy},
                   {"order", r.order}, {"train_frames", r.train_frames}, {"test_frames", r.test_frames},
                   {"train_ms_per_frame", r.train_ms_per_frame}, {"test_ms_per_frame", r.test_ms_per_frame},
                   {"test_file_order_ms_per_frame", r.test_file_order_ms_per_frame}},
                  order_json);
      }
    } else if (report_cmd->parsed()) {
      const ReportResult r = WriteReport(report_options, std::cout);
      std::cout << "wrote " << r.html << " (" << r.sections.size() << " sections, " << r.images.size() << " images)\n";
    } else if (tune_cmd->parsed()) {
      for (const std::string& p : tune_params) tune.params.push_back(ParseSweptParameter(p, "--param"));
      std::tie(tune.shard_index, tune.shard_count) = ParseShard(tune_shard);
      const TuneReport report = RunTune(tune, std::cout);
      if (tune.shard_out.empty()) {
        std::cout << "\n" << FormatTune(report);
        std::filesystem::create_directories(tune_out);
        seeksim::sim::WriteTextAtomically(TuneCsv(report), tune_out + "/tune.csv");
        std::cout << "wrote " << tune_out << "/tune.csv\n";
        if (!tune_json.empty()) {
          WriteJson(TuneJson(report), tune_json);
          std::cout << "wrote " << tune_json << "\n";
        }
      }
    } else if (robust_cmd->parsed()) {
      for (const std::string& f : robust_faults) robust.faults.push_back(ParseSweptParameter(f, "--fault"));
      const RobustnessReport report = RunRobustness(robust, std::cout);
      std::cout << "\n" << FormatRobustness(report);
      std::filesystem::create_directories(robust_out);
      const std::string png = robust_out + "/robustness.png";
      PlotRobustness(report, png);
      std::cout << "plot: " << png << "\n";
      if (!robust_json.empty()) {
        WriteJson(RobustnessJson(report), robust_json);
        std::cout << "wrote " << robust_json << "\n";
      }
    } else if (scenes_cmd->parsed()) {
      for (const SceneInfo& s : ShippedScenes()) {
        const seeksim::sim::World world = seeksim::sim::World::FromFile(s.path);
        std::cout << s.name << "  (" << s.path << ")\n  cameras:";
        for (const std::string& c : world.camera_names()) std::cout << " " << c;
        std::cout << "\n  robot camera: " << s.robot_camera << ", sensor: " << s.default_noise << "\n";
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "seeksim: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
