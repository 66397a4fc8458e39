#include "tests/fuzz/fuzz_targets.h"

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <random>

#include <opencv2/imgcodecs.hpp>

#include "detector/fusion/bayes_net.h"
#include "detector/fusion/fusion_detector.h"
#include "detector/graph/check_order.h"
#include "detector/graph/template_graph.h"
#include "scenarios/datasets/bop_models.h"
#include "scenarios/datasets/bop_reader.h"
#include "scenarios/datasets/frame_file.h"
#include "scenarios/report/tune_csv.h"
#include "scenarios/experiments/detection_scenario.h"
#include "scenarios/experiments/green_box_scenario.h"
#include "scenarios/setup/hand_trajectory.h"
#include "scenarios/experiments/interaction_scenario.h"
#include "scenarios/experiments/scene_catalog.h"
#include "sim/check.h"
#include "sim/sensor_noise.h"
#include "sim/world.h"

namespace seeksim::fuzz {
namespace {

// seeksim::Error is the expected way to reject bad input.
template <typename F>
void Rejecting(F&& load) {
  try {
    load();
  } catch (const Error&) {
  }
}

// YAML text the file loaders would have refused as "not valid YAML" gives no node.
std::optional<YAML::Node> ParseYaml(const std::string& bytes) {
  try {
    return YAML::Load(bytes);
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

}  // namespace

void ScenarioYaml(const std::string& bytes) {
  // Every kind's loader sees every input: each must load it or reject it with seeksim::Error.
  if (const auto root = ParseYaml(bytes)) {
    Rejecting([&] { scenarios::InteractionScenario::FromYaml(*root, "fuzz.yaml"); });
    Rejecting([&] { scenarios::GreenBoxScenarioFromYaml(*root, "fuzz.yaml"); });
    Rejecting([&] { scenarios::DetectionScenarioFromYaml(*root, "fuzz.yaml"); });
  }
}

void TemplateYaml(const std::string& bytes) {
  Rejecting([&] { detector::graph::TargetTemplates::Parse(bytes, "fuzz.yaml"); });
}

void OrderJson(const std::string& bytes) {
  static const detector::graph::TargetTemplates target =
      detector::graph::TargetTemplates::Load(detector::graph::ShippedTemplatePath("pointing_hand"));
  Rejecting([&] { detector::graph::ParseOrder(bytes, "fuzz.json", target); });
}

void CptJson(const std::string& bytes) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(bytes);
  } catch (const nlohmann::json::exception&) {
    return;  // FusionModel::Load reports these as "not valid JSON"
  }
  Rejecting([&] { detector::fusion::BayesNet::FromJson(j, "fuzz.json"); });
}

void ModelJson(const std::string& bytes) {
  // A directory holding the template images a trained model names (template_0.png ... template_4.png).
  static const std::string directory = [] {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("seeksim_fuzz_model_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    cv::Mat face(100, 150, CV_8UC3);
    cv::randu(face, 0, 255);
    for (int k = 0; k < 5; ++k) cv::imwrite((dir / ("template_" + std::to_string(k) + ".png")).string(), face);
    return dir.string();
  }();
  Rejecting([&] { detector::fusion::FusionModel::Parse(bytes, directory, "fuzz.json"); });
}

void DatasetJson(const std::string& bytes) {
  // A one-frame dataset whose JSON files the input replaces in turn: its first byte picks which
  // (dataset.json, objects.json, scene_camera.json, scene_gt.json), the rest is the file.
  namespace fs = std::filesystem;
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("seeksim_fuzz_dataset_" + std::to_string(getpid()));
    fs::create_directories(d / "train/000000/rgb");
    fs::create_directories(d / "train/000000/depth");
    fs::create_directories(d / "train/000000/mask_visib");
    cv::imwrite((d / "train/000000/rgb/000000.png").string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar(10, 20, 30)));
    cv::imwrite((d / "train/000000/depth/000000.png").string(), cv::Mat(8, 8, CV_16UC1, cv::Scalar(800)));
    cv::imwrite((d / "train/000000/mask_visib/000000_000000.png").string(), cv::Mat(8, 8, CV_8UC1, cv::Scalar(255)));
    return d;
  }();
  static const char* const kFiles[] = {"dataset.json", "objects.json", "train/000000/scene_camera.json", "train/000000/scene_gt.json"};
  static const char* const kValid[] = {
      R"({"schema_version": 1, "scenario_kind": "detection", "frames": 1, "seed": 1, "split": "train"})",
      R"({"1": {"name": "green_box", "body": "green_box", "scale": 1.0}})",
      R"({"0": {"cam_K": [500, 0, 4, 0, 500, 4, 0, 0, 1], "depth_scale": 1.0, "cam_R_w2c": [1, 0, 0, 0, 1, 0, 0, 0, 1],
               "cam_t_w2c": [0, 0, 0]}})",
      R"({"0": [{"obj_id": 1, "cam_R_m2c": [1, 0, 0, 0, 1, 0, 0, 0, 1], "cam_t_m2c": [0, 0, 800]}]})"};
  if (bytes.empty()) return;
  const int replaced = static_cast<unsigned char>(bytes[0]) % 4;
  for (int k = 0; k < 4; ++k) {
    std::ofstream(dir / kFiles[k], std::ios::binary | std::ios::trunc) << (k == replaced ? bytes.substr(1) : kValid[k]);
  }
  Rejecting([&] {
    const scenarios::BopReader reader(dir.string());
    for (int i = 0; i < reader.frames() && i < 2; ++i) reader.Frame(i, true);
  });
}

void FrameIntrinsics(const std::string& bytes) {
  // A tiny colour + depth PNG pair read with an intrinsics file the input gives: its first byte picks
  // the kind (PCL's intrinsics.xml, JSON, YAML), the rest is the file.
  namespace fs = std::filesystem;
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("seeksim_fuzz_frame_" + std::to_string(getpid()));
    fs::create_directories(d);
    cv::imwrite((d / "f_rgb.png").string(), cv::Mat(8, 6, CV_8UC3, cv::Scalar(10, 20, 30)));
    cv::imwrite((d / "f_depth.png").string(), cv::Mat(8, 6, CV_16UC1, cv::Scalar(800)));
    return d;
  }();
  static const char* const kNames[] = {"intrinsics.xml", "intrinsics.json", "intrinsics.yaml"};
  if (bytes.empty()) return;
  const fs::path file = dir / kNames[static_cast<unsigned char>(bytes[0]) % 3];
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes.substr(1);
  scenarios::FrameFileOptions o;
  o.path = (dir / "f_rgb.png").string();
  o.intrinsics = file.string();
  Rejecting([&] { scenarios::ReadFrameFile(o); });
}

void FramePcd(const std::string& bytes) {
  namespace fs = std::filesystem;
  static const fs::path file = fs::temp_directory_path() / ("seeksim_fuzz_frame_" + std::to_string(getpid()) + ".pcd");
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  scenarios::FrameFileOptions o;
  o.path = file.string();
  Rejecting([&] { scenarios::ReadFrameFile(o); });
}

void FramePng(const std::string& bytes) {
  // A TUM-style sequence (rgb/1.png, depth/1.png, associations.txt) of which the input replaces one
  // file, chosen by its content: a 16-bit grey PNG is the depth image, another PNG the colour image,
  // anything else associations.txt. Read from the colour image, as `--frame rgb/1.png` would.
  namespace fs = std::filesystem;
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("seeksim_fuzz_png_" + std::to_string(getpid()));
    fs::create_directories(d / "rgb");
    fs::create_directories(d / "depth");
    return d;
  }();
  static const std::string colour = [] {
    std::vector<unsigned char> b;
    cv::imencode(".png", cv::Mat(8, 6, CV_8UC3, cv::Scalar(10, 20, 30)), b);
    return std::string(b.begin(), b.end());
  }();
  static const std::string depth = [] {
    std::vector<unsigned char> b;
    cv::imencode(".png", cv::Mat(8, 6, CV_16UC1, cv::Scalar(4000)), b);
    return std::string(b.begin(), b.end());
  }();
  static const std::string associations = "# timestamp rgb timestamp depth\n1.0 rgb/1.png 1.0 depth/1.png\n";
  const bool png = bytes.size() >= 26 && bytes.compare(1, 3, "PNG") == 0;
  const bool is_depth = png && bytes[24] == 16 && bytes[25] == 0;
  std::ofstream(dir / "rgb/1.png", std::ios::binary | std::ios::trunc) << (png && !is_depth ? bytes : colour);
  std::ofstream(dir / "depth/1.png", std::ios::binary | std::ios::trunc) << (is_depth ? bytes : depth);
  std::ofstream(dir / "associations.txt", std::ios::binary | std::ios::trunc) << (png ? associations : bytes);
  scenarios::FrameFileOptions o;
  o.path = (dir / "rgb/1.png").string();
  o.K = std::array<double, 4>{50, 50, 2.5, 3.5};
  o.depth_scale = 5000;
  Rejecting([&] { scenarios::ReadFrameFile(o); });
}

void PlyModel(const std::string& bytes) {
  namespace fs = std::filesystem;
  static const fs::path file = fs::temp_directory_path() / ("seeksim_fuzz_model_" + std::to_string(getpid()) + ".ply");
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  Rejecting([&] { scenarios::ReadPlyModel(file.string()); });
}

void NoisePreset(const std::string& bytes) {
  namespace fs = std::filesystem;
  static const fs::path file = fs::temp_directory_path() / ("seeksim_fuzz_preset_" + std::to_string(getpid()) + ".yaml");
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  Rejecting([&] {
    const sim::SensorNoiseOptions o = sim::SensorNoiseOptions::Load(file.string());
    sim::RgbdFrame f;
    f.intrinsics = sim::CameraIntrinsics::FromFovy(1.0, 16, 12);
    f.rgb = cv::Mat(12, 16, CV_8UC3, cv::Scalar(40, 120, 200));
    f.depth = cv::Mat(12, 16, CV_32FC1, cv::Scalar(1.2f));
    f.geom_labels = cv::Mat(12, 16, CV_32SC1, cv::Scalar(3));
    f.V_C << 0.3, -0.2, 0.1, 0.05, 0.02, -0.1;
    std::mt19937_64 rng(1);
    sim::ColourCameraState state;
    for (int i = 0; i < 2; ++i, f.time += 0.1) sim::ApplySensorNoise(o, rng, f, &state);
  });
}

void TuneCsv(const std::string& bytes) {
  Rejecting([&] {
    const scenarios::TuneCsv t = scenarios::ParseTuneCsv(bytes, "fuzz.csv");
    const std::vector<int> plotted = {t.Column("snapshots_mean"), t.Column("error_mm_median"), t.Column("success_rate")};
    for (size_t r = 0; r < t.rows.size(); ++r) t.Finite(r, plotted);
  });
}

void TrajectoryYaml(const std::string& bytes) {
  static sim::World world = scenarios::LoadScene(scenarios::ResolveScene("baxter_pointing"));
  static scenarios::HandRig rig(world);
  const auto keyframes = ParseYaml(bytes);
  if (!keyframes) return;
  Rejecting([&] {
    const scenarios::HandTrajectory tr = scenarios::HandTrajectory::FromYaml(
        *keyframes, "fuzz.yaml: hand.keyframes", rig, [](const std::string& name) -> Eigen::Vector3d {
          if (name == "mug") return Eigen::Vector3d(1.17, -0.16, -0.13);
          SEEKSIM_THROW("no object '" << name << "'");
        });
    for (int k = 0; k <= 10; ++k) rig.Apply(tr.At(tr.end_time() * k / 10.0));
  });
}

void Mjcf(const std::string& bytes) {
  Rejecting([&] {
    sim::World world = sim::World::FromString(bytes, "fuzz.xml");
    world.Step(5);
  });
}

const std::vector<Target>& Targets() {
  static const std::vector<Target> targets = {
      {"scenario_yaml_fuzz", ScenarioYaml}, {"template_yaml_fuzz", TemplateYaml},
      {"order_json_fuzz", OrderJson},       {"cpt_json_fuzz", CptJson},
      {"trajectory_yaml_fuzz", TrajectoryYaml}, {"mjcf_fuzz", Mjcf}, {"model_json_fuzz", ModelJson},
      {"dataset_json_fuzz", DatasetJson}, {"tune_csv_fuzz", TuneCsv}, {"frame_intrinsics_fuzz", FrameIntrinsics},
      {"noise_preset_fuzz", NoisePreset}, {"frame_pcd_fuzz", FramePcd}, {"frame_png_fuzz", FramePng},
      {"ply_model_fuzz", PlyModel}};
  return targets;
}

}  // namespace seeksim::fuzz
