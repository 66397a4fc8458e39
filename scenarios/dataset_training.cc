#include "scenarios/dataset_training.h"

#include "planner/arm_region_analyzer.h"
#include "scenarios/bop_reader.h"
#include "sim/check.h"

namespace seeksim::scenarios {

GreenBoxTrainingResult TrainCptFromDataset(const std::string& dataset, const std::string& base_model, std::ostream& progress) {
  const BopReader reader(dataset);
  SEEKSIM_THROW_UNLESS(reader.request().value("scenario_kind", "") == "green_box",
                       dataset << ": train-cpt needs a green_box dataset, not '" << reader.request().value("scenario_kind", "")
                               << "'");
  GreenBoxTrainingResult result;
  result.model = detector::fusion::FusionModel::Load(base_model);
  std::vector<sim::RgbdFrame> frames;
  std::vector<Eigen::Isometry3d> poses;
  std::vector<Eigen::Vector3d> truths;
  int with_box = 0;
  for (int i = 0; i < reader.frames(); ++i) {
    BopFrame f = reader.Frame(i);
    Eigen::Vector3d box = Eigen::Vector3d::Constant(NAN);
    for (const BopObjectInstance& o : f.objects) {
      if (o.name == "green_box") box = o.X_BM.translation();  // labels only
    }
    with_box += box.allFinite();
    poses.push_back(f.frame.X_BC);
    truths.push_back(box);
    frames.push_back(std::move(f.frame));
  }
  progress << dataset << ": " << frames.size() << " frames, the box visible in " << with_box << "\n";
  result.model.cpt = CountCpt(result.model, frames, poses, truths, planner::ViewOptions{}.border, &result.samples);
  result.images = static_cast<int>(frames.size());
  return result;
}

}  // namespace seeksim::scenarios
