#include "scenarios/setup/target_dataset.h"

#include <cmath>
#include <memory>
#include <random>

#include "scenarios/experiments/scene_catalog.h"
#include "scenarios/experiments/target_scene_file.h"
#include "scenarios/setup/target_placer.h"
#include "sim/arm.h"
#include "sim/check.h"
#include "sim/renderer.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios {
namespace {

using Rng = std::mt19937_64;

// Surfaces most of whose pixels show the target's bodies (body labels at the graph's pixels).
std::vector<int> TargetNodes(const detector::graph::SceneGraph& g, const cv::Mat& body_labels, int step,
                             const TargetPlacer& placer) {
  std::vector<int> out;
  for (const detector::graph::SurfaceNode& n : g.nodes()) {
    size_t on = 0;
    for (const cv::Point& p : n.pixels) on += placer.IsTargetBody(body_labels.at<int>(p.y * step, p.x * step));
    if (!n.pixels.empty() && 2 * on > n.pixels.size()) out.push_back(n.id);
  }
  return out;
}

}  // namespace

struct TargetScene::Impl {
  SceneInfo info;
  sim::World world;
  sim::Arm arm;
  Eigen::VectorXd home;
  Eigen::Vector3d home_eye;
  sim::Renderer renderer;
  std::unique_ptr<TargetPlacer> placer;
  bool present = false;
  explicit Impl(const std::string& target)
      : info(SceneOfTarget(target)), world(LoadScene(info)), arm(world, info.arm_joints, info.robot_camera),
        home(arm.joint_positions()), home_eye(arm.camera_pose().translation()), renderer(world),
        placer(MakePlacer(target, world)) {}
};

TargetScene::TargetScene(const std::string& target) : impl_(std::make_unique<Impl>(target)) {}
TargetScene::~TargetScene() { impl_->placer->Restore(); }

Eigen::Vector3d TargetScene::Place(bool present, Rng& rng) {
  impl_->placer->Restore();
  impl_->world.Reset(impl_->info.keyframe);
  impl_->present = present;
  return impl_->placer->Place(present, rng);
}

std::optional<sim::RgbdFrame> TargetScene::PlaceAndView(bool present, std::mt19937_64& rng, int width, int height,
                                                        double light_scale, double min_range, int draws) {
  for (int draw = 0; draw < draws; ++draw) {
    const Eigen::Vector3d look = Place(present, rng);
    std::optional<sim::RgbdFrame> frame = View(look, rng, width, height, light_scale, min_range);
    if (frame) return frame;
  }
  return std::nullopt;
}

std::optional<sim::RgbdFrame> TargetScene::View(const Eigen::Vector3d& look, Rng& rng, int width, int height,
                                                double light_scale, double min_range) {
  return Look(impl_->placer->Eye(impl_->home_eye, look, rng), look, false, width, height, light_scale, min_range);
}

std::optional<sim::RgbdFrame> TargetScene::ViewFrom(const Eigen::Vector3d& eye, const Eigen::Vector3d& look, int width,
                                                    int height, double light_scale, double min_range) {
  return Look(eye, look, true, width, height, light_scale, min_range);
}

std::optional<sim::RgbdFrame> TargetScene::Look(const Eigen::Vector3d& eye, const Eigen::Vector3d& look, bool free_roll,
                                                int width, int height, double light_scale, double min_range) {
  sim::IkOptions ik;
  ik.initial_guesses = {impl_->home};
  ik.free_roll = free_roll;
  const sim::IkResult solution = impl_->arm.SolveIk(sim::LookAtPose(eye, look), ik);
  if (!solution.solved()) return std::nullopt;
  impl_->arm.SetJointPositions(solution.q);
  sim::RenderOptions render;
  render.width = width;
  render.height = height;
  render.light_scale = light_scale;
  sim::RgbdFrame frame = impl_->renderer.Render(impl_->world, impl_->world.camera_id(impl_->info.robot_camera), render);
  if (impl_->present && min_range > 0) {
    long target = 0, too_near = 0;
    for (int v = 0; v < frame.body_labels.rows; ++v) {
      for (int u = 0; u < frame.body_labels.cols; ++u) {
        if (!impl_->placer->IsTargetBody(frame.body_labels.at<int>(v, u))) continue;
        ++target;
        too_near += frame.depth.at<float>(v, u) < min_range;
      }
    }
    if (too_near > target / 100) return std::nullopt;
  }
  return frame;
}

TargetTruth TargetScene::Truth(const detector::graph::SceneGraph* graph, const sim::RgbdFrame& frame, int step) const {
  TargetTruth truth;
  truth.present = impl_->present;
  if (truth.present) impl_->placer->ReadTruth(truth);
  if (graph) truth.target_nodes = TargetNodes(*graph, frame.body_labels, step, *impl_->placer);
  return truth;
}

sim::World& TargetScene::world() { return impl_->world; }
sim::Renderer& TargetScene::renderer() { return impl_->renderer; }
const sim::World& TargetScene::world() const { return impl_->world; }

std::vector<LabelledGraph> GenerateTargetFrames(const TargetDatasetOptions& o, std::ostream& log) {
  SEEKSIM_THROW_UNLESS(o.targets >= 0 && o.backgrounds >= 0 && o.targets + o.backgrounds > 0,
                       o.target << " dataset: --train/--test/--backgrounds must give at least one frame");
  TargetScene scene(o.target);
  Rng rng(o.seed);
  std::vector<LabelledGraph> frames;
  const int total = o.targets + o.backgrounds;
  int redraws = 0;
  for (int i = 0; i < total; ++i) {
    const bool present = i < o.targets;
    const Eigen::Vector3d look = scene.Place(present, rng);
    std::optional<sim::RgbdFrame> frame = scene.View(look, rng, o.width, o.height, 1.0, o.noise.min_range);
    if (!frame) {
      // Redraw this frame's randomization (the seed sequence stays deterministic).
      SEEKSIM_THROW_UNLESS(++redraws < 20 * total,
                           o.target << " dataset: the wrist camera cannot reach the sampled views, or sees the target "
                                       "only nearer than the sensor's minimum range");
      --i;
      continue;
    }
    Rng noise_rng(rng());
    sim::ApplySensorNoise(o.noise, noise_rng, *frame);
    LabelledGraph item{detector::graph::SceneGraph::Build(*frame, o.segmentation), {}, 0};
    item.segmentation_ms = item.graph.segmentation_ms;
    item.truth = scene.Truth(&item.graph, *frame, item.graph.grid_step());
    if (o.on_frame) o.on_frame(i, *frame, item);
    frames.push_back(std::move(item));
    if ((i + 1) % 10 == 0 || i + 1 == total) log << "  " << o.target << " frames: " << i + 1 << "/" << total << "\n" << std::flush;
  }
  return frames;
}

const std::vector<double>& DrawerCabinetScales() {
  static const std::vector<double> scales = {0.85, 0.90, 0.95, 1.00, 1.05, 1.10, 1.15};
  return scales;
}


}  // namespace seeksim::scenarios
