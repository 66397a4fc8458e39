#include "tests/fuzz/fuzz_targets.h"

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "detector/fusion/bayes_net.h"
#include "detector/fusion/fusion_detector.h"
#include "detector/graph/check_order.h"
#include "detector/graph/template_graph.h"
#include "scenarios/experiments/detection_scenario.h"
#include "scenarios/experiments/green_box_scenario.h"
#include "scenarios/setup/hand_trajectory.h"
#include "scenarios/experiments/interaction_scenario.h"
#include "scenarios/experiments/scene_catalog.h"
#include "sim/check.h"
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
      {"trajectory_yaml_fuzz", TrajectoryYaml}, {"mjcf_fuzz", Mjcf}, {"model_json_fuzz", ModelJson}};
  return targets;
}

}  // namespace seeksim::fuzz
