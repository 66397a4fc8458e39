#include "scenarios/datasets/frame_source.h"

#include <random>

#include "planner/region.h"
#include "scenarios/experiments/detection_scenario.h"
#include "scenarios/experiments/green_box_scenario.h"
#include "scenarios/setup/green_box_layout.h"
#include "scenarios/setup/green_box_setup.h"
#include "scenarios/setup/target_dataset.h"
#include "sim/check.h"
#include "sim/fault_injection.h"
#include "sim/frame_io.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios {

namespace {

// BOP's cameras are pinholes: a dataset's images are the camera's undistorted, which for a render is
// the render itself. So the camera model is applied without its lens (no resampling of the labels,
// which the annotations must match pixel for pixel).
sim::SensorNoiseOptions PinholeCamera(sim::SensorNoiseOptions o) {
  o.colour.k1 = o.colour.k2 = o.colour.p1 = o.colour.p2 = o.colour.k3 = 0;
  return o;
}

}  // namespace
namespace {

using Rng = std::mt19937_64;

double Uniform(Rng& rng, double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }

constexpr int kViewDraws = 50;  // redraws of an unreachable view before a frame fails

class GreenBoxSource final : public FrameSource {
 public:
  GreenBoxSource(GreenBoxTrialOptions o, int width, int height) : o_(std::move(o)), scene_(GreenBoxScene::Load()) {
    if (width > 0) o_.view.width = width;
    if (height > 0) o_.view.height = height;
    o_.view.faults.Validate(o_.scenario + ": faults");
    scene_.world->Reset("home");
    annotator_ = std::make_unique<BopAnnotator>(*scene_.world, ObjectCatalogue::Default(), o_.scenario);
  }

  SourceFrame Render(int index, std::uint64_t seed) override {
    Rng rng(seed);
    const double half = o_.search.workspace.side / 2;
    const bool present = Uniform(rng, 0, 1) >= o_.absent_rate;
    const GreenBoxLayout layout = SetUpGreenBoxTrial(scene_, o_, index, present, rng);
    const Eigen::Vector3d& box = layout.box;
    const double luminosity = layout.luminosity * o_.view.light_scale * o_.view.faults.luminosity;
    sim::IkOptions ik;
    ik.free_roll = true;
    ik.initial_guesses = {scene_.arm->joint_positions()};
    for (int draw = 0; draw < kViewDraws; ++draw) {
      // Half the views look near the box, the others anywhere over the workspace.
      const bool near_box = present && Uniform(rng, 0, 1) < 0.5;
      const Eigen::Vector2d centre = near_box ? Eigen::Vector2d(box.x() + Uniform(rng, -0.15, 0.15), box.y() + Uniform(rng, -0.15, 0.15))
                                              : Eigen::Vector2d(Uniform(rng, -half, half), Uniform(rng, -half, half));
      const double height = Uniform(rng, 0.35, 0.9);
      const sim::IkResult solution =
          scene_.arm->SolveIk(planner::LookDownPose(centre, height, o_.search.workspace.floor_z), ik);
      if (!solution.solved()) continue;
      scene_.arm->SetJointPositions(solution.q);
      SourceFrame out;
      sim::RenderOptions render;
      render.width = o_.view.width;
      render.height = o_.view.height;
      render.light_scale = luminosity;
      out.frame = scene_.renderer->Render(*scene_.world, scene_.world->camera_id(scene_.arm->camera()), render);
      if (o_.view.noise.enabled()) sim::ApplySensorNoise(PinholeCamera(o_.view.noise), rng, out.frame);
      sim::ApplyFrameFaults(o_.view.faults, rng, out.frame);
      out.depth_mm = sim::DepthToMillimetres(out.frame.depth);
      out.instances = annotator_->Annotate(*scene_.world, *scene_.renderer, out.frame, out.depth_mm);
      out.info["box_present"] = present;
      out.info["luminosity"] = luminosity;
      out.info["view_centre"] = {centre.x(), centre.y()};
      out.info["view_height"] = height;
      return out;
    }
    SEEKSIM_THROW(o_.scenario << ": frame " << index << ": no reachable view in " << kViewDraws << " draws");
  }

  const sim::World& world() const override { return *scene_.world; }
  int width() const override { return o_.view.width; }
  int height() const override { return o_.view.height; }

 private:
  GreenBoxTrialOptions o_;
  GreenBoxScene scene_;
};

class DetectionSource final : public FrameSource {
 public:
  DetectionSource(DetectionScenario s, int width, int height)
      : s_(std::move(s)), noise_(sim::SensorNoiseOptions::FromName(s_.noise)), scene_(s_.target) {
    if (width > 0) s_.width = width;
    if (height > 0) s_.height = height;
    s_.faults.Validate(s_.name + ": faults");
    annotator_ = std::make_unique<BopAnnotator>(scene_.world(), ObjectCatalogue::Default(), s_.name);
  }

  SourceFrame Render(int index, std::uint64_t seed) override {
    Rng rng(seed);
    const bool present = Uniform(rng, 0, 1) >= s_.absent_rate;
    std::optional<sim::RgbdFrame> frame =
        scene_.PlaceAndView(present, rng, s_.width, s_.height, s_.faults.luminosity, noise_.min_range, kViewDraws);
    SEEKSIM_THROW_UNLESS(frame, s_.name << ": frame " << index << ": no reachable view with the target beyond the sensor's minimum range in "
                                        << kViewDraws << " draws");
    SourceFrame out;
    out.frame = std::move(*frame);
    sim::ApplySensorNoise(PinholeCamera(noise_), rng, out.frame);
    sim::ApplyFrameFaults(s_.faults, rng, out.frame);
    out.depth_mm = sim::DepthToMillimetres(out.frame.depth);
    out.instances = annotator_->Annotate(scene_.world(), scene_.renderer(), out.frame, out.depth_mm);
    out.info["target"] = s_.target;
    out.info["target_present"] = present;
    out.info["luminosity"] = s_.faults.luminosity;
    return out;
  }

  const sim::World& world() const override { return scene_.world(); }
  int width() const override { return s_.width; }
  int height() const override { return s_.height; }

 private:
  DetectionScenario s_;
  sim::SensorNoiseOptions noise_;
  TargetScene scene_;
};

}  // namespace

const std::vector<DatasetKind>& DatasetKinds() {
  static const std::vector<DatasetKind> kinds = {
      {"green_box", DatasetUse::kCpts,
       [](const ScenarioFile& f, int width, int height) -> std::unique_ptr<FrameSource> {
         GreenBoxTrialOptions o = GreenBoxScenarioFromYaml(f.root, f.file);
         o.scenario = f.name;
         return std::make_unique<GreenBoxSource>(std::move(o), width, height);
       }},
      {"detection", DatasetUse::kCheckOrders,
       [](const ScenarioFile& f, int width, int height) -> std::unique_ptr<FrameSource> {
         DetectionScenario s = DetectionScenarioFromYaml(f.root, f.file);
         s.name = f.name;
         return std::make_unique<DetectionSource>(std::move(s), width, height);
       }},
  };
  return kinds;
}

const DatasetKind* DatasetKindNamed(const std::string& kind) {
  for (const DatasetKind& k : DatasetKinds()) {
    if (k.kind == kind) return &k;
  }
  return nullptr;
}

const DatasetKind& FindDatasetKind(const std::string& kind, const std::string& where) {
  if (const DatasetKind* k = DatasetKindNamed(kind)) return *k;
  std::string known;
  for (const DatasetKind& k : DatasetKinds()) known += (known.empty() ? "" : " and ") + k.kind;
  SEEKSIM_THROW(where << ": datasets are generated from " << known << " scenarios, not kind '" << kind << "'");
}

std::unique_ptr<FrameSource> MakeFrameSource(const ScenarioFile& f, int width, int height) {
  SEEKSIM_THROW_UNLESS(width >= 0 && height >= 0, "frame source: width/height must be >= 0");
  return FindDatasetKind(f.kind, f.file).make(f, width, height);
}

}  // namespace seeksim::scenarios
