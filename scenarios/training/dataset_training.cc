#include "scenarios/training/dataset_training.h"

#include <filesystem>
#include <optional>

#include "detector/graph/check_order.h"
#include "detector/graph/scene_graph.h"
#include "detector/graph/template_graph.h"
#include "scenarios/experiments/view_options.h"
#include "scenarios/experiments/build_info.h"
#include "scenarios/datasets/bop_reader.h"
#include "scenarios/datasets/frame_source.h"
#include "scenarios/training/training_tables.h"
#include "sim/check.h"

namespace seeksim::scenarios {

GreenBoxLabelledFrames LoadGreenBoxFrames(const std::string& dataset) {
  const BopReader reader(dataset);
  const std::string kind = reader.request().value("scenario_kind", "");
  const DatasetKind* dataset_kind = DatasetKindNamed(kind);
  SEEKSIM_THROW_UNLESS(dataset_kind && dataset_kind->use == DatasetUse::kCpts,
                       dataset << ": CPTs are counted over a green_box dataset, not '" << kind << "'");
  GreenBoxLabelledFrames out;
  for (int i = 0; i < reader.frames(); ++i) {
    BopFrame f = reader.Frame(i);
    Eigen::Vector3d box = Eigen::Vector3d::Constant(NAN);
    for (const BopObjectInstance& o : f.objects) {
      if (o.name == "green_box") box = o.X_BM.translation();  // labels only
    }
    out.with_box += box.allFinite();
    out.poses.push_back(f.frame.X_BC);
    out.truths.push_back(box);
    out.frames.push_back(std::move(f.frame));
  }
  return out;
}

GreenBoxTrainingResult TrainCptFromDataset(const std::string& dataset, const std::string& base_model, std::ostream& progress) {
  const GreenBoxLabelledFrames data = LoadGreenBoxFrames(dataset);
  GreenBoxTrainingResult result;
  result.model = detector::fusion::FusionModel::Load(base_model);
  progress << dataset << ": " << data.frames.size() << " frames, the box visible in " << data.with_box << "\n";
  result.model.cpt = CountCpt(result.model, data.frames, data.poses, data.truths, ViewOptions{}.border, &result.samples);
  result.model.sensor_order = LearnSampleSensorOrder(result.model, result.samples);
  progress << FormatSensorOrder(result.model.sensor_order);
  result.images = static_cast<int>(data.frames.size());
  return result;
}

namespace {

std::vector<detector::graph::SceneGraph> Graphs(const BopReader& reader, const std::string& dir, std::ostream& progress) {
  std::vector<detector::graph::SceneGraph> graphs;
  size_t most = 0;
  for (int i = 0; i < reader.frames(); ++i) {
    graphs.push_back(detector::graph::SceneGraph::Build(reader.Frame(i).frame, {}));
    most = std::max(most, graphs.back().nodes().size());
  }
  progress << dir << ": " << graphs.size() << " scene graphs (at most " << most << " surfaces)\n";
  return graphs;
}

std::vector<const detector::graph::SceneGraph*> Pointers(const std::vector<detector::graph::SceneGraph>& graphs) {
  std::vector<const detector::graph::SceneGraph*> p;
  for (const auto& g : graphs) p.push_back(&g);
  return p;
}

// An order is learned for one target over frames of a detection scenario of that target.
void CheckDetectionDataset(const BopReader& reader, const std::string& dir, const std::string& target) {
  const std::string kind = reader.request().value("scenario_kind", "");
  const DatasetKind* dataset_kind = DatasetKindNamed(kind);
  SEEKSIM_THROW_UNLESS(dataset_kind && dataset_kind->use == DatasetUse::kCheckOrders,
                       dir << ": a check order is learned over a detection dataset, not a '" << kind << "' one (scenario '"
                           << reader.request().value("scenario", "") << "')");
  const std::string for_target = reader.request().value("target", target);
  SEEKSIM_THROW_UNLESS(for_target == target, dir << ": the dataset was generated for target '" << for_target << "', not '"
                                                 << target << "'");
}

}  // namespace

OrderFromDataset LearnOrderFromDataset(const std::string& train, const std::string& test, const std::string& target_name,
                                       const std::string& policy, const std::string& out, std::ostream& progress) {
  namespace graph = detector::graph;
  const graph::TargetTemplates target = graph::TargetTemplates::Load(
      graph::TemplatePath(target_name));
  const BopReader train_reader(train);
  CheckDetectionDataset(train_reader, train, target.target);
  std::optional<BopReader> test_reader;
  if (!test.empty()) {
    test_reader.emplace(test);
    CheckDetectionDataset(*test_reader, test, target.target);
  }
  const std::vector<graph::SceneGraph> train_graphs = Graphs(train_reader, train, progress);
  const graph::OrderTrainingSet train_set = graph::OrderTrainingSet::Record(target, Pointers(train_graphs));
  const std::uint64_t seed = train_reader.request().value("seed", 1);
  const graph::LearnedOrder learned = graph::MakeCheckOrderPolicy(policy)->Learn(target, train_set, seed);
  OrderFromDataset r;
  r.target = target.target;
  r.policy = learned.policy;
  for (int f : learned.order) r.order.push_back(target.constraints[f].name);
  r.train_frames = static_cast<int>(train_graphs.size());
  r.train_ms_per_frame = 1000 * learned.training_seconds / std::max(1, r.train_frames);
  if (test_reader) {
    const std::vector<graph::SceneGraph> test_graphs = Graphs(*test_reader, test, progress);
    const graph::OrderTrainingSet test_set = graph::OrderTrainingSet::Record(target, Pointers(test_graphs));
    std::vector<int> file_order(target.constraints.size());
    for (size_t f = 0; f < file_order.size(); ++f) file_order[f] = static_cast<int>(f);
    r.test_frames = static_cast<int>(test_graphs.size());
    r.test_ms_per_frame = 1000 * graph::Replay(target, test_set, learned.order).modelled_seconds / std::max(1, r.test_frames);
    r.test_file_order_ms_per_frame =
        1000 * graph::Replay(target, test_set, file_order).modelled_seconds / std::max(1, r.test_frames);
  }
  nlohmann::json provenance = {{"dataset", train}, {"dataset_scenario", train_reader.request().value("scenario", "")},
                               {"dataset_seed", seed}, {"dataset_frames", r.train_frames},
                               {"dataset_git_revision", train_reader.request().value("git_revision", "")},
                               {"git_revision", kGitRevision}, {"version", kVersion}};
  if (!test.empty()) {
    provenance["test_dataset"] = test;
    provenance["test_ms_per_frame"] = r.test_ms_per_frame;
    provenance["test_file_order_ms_per_frame"] = r.test_file_order_ms_per_frame;
  }
  const std::filesystem::path parent = std::filesystem::path(out).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  graph::SaveOrder(learned, target, out, provenance);
  return r;
}

}  // namespace seeksim::scenarios
