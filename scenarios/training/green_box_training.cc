#include "scenarios/training/green_box_training.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

#include "scenarios/experiments/view_options.h"
#include "planner/region.h"
#include "scenarios/setup/green_box_setup.h"
#include "sim/check.h"
#include "sim/ground_truth.h"

namespace seeksim::scenarios {
namespace fusion = detector::fusion;

namespace {

// Seed 001 trains from 6 arm positions: here 2 views at each of 3 heights.
struct TrainingView {
  Eigen::Vector2d centre;
  double height;
};
const TrainingView kViews[] = {{{0.285, 0.285}, 0.8}, {{-0.285, -0.285}, 0.8}, {{0.30, -0.15}, 0.5},
                               {{-0.20, 0.35}, 0.5},  {{0.35, 0.20}, 0.3},     {{-0.30, -0.30}, 0.3}};

cv::Mat BoxMask(const sim::World& world, const sim::RgbdFrame& frame, int box_body) {
  for (const sim::VisibleTruth& v : sim::VisibleObjects(world, frame)) {
    if (v.object.body == box_body) return v.mask;
  }
  return cv::Mat::zeros(frame.rgb.size(), CV_8UC1);
}

}  // namespace

fusion::BayesNet CountCpt(const fusion::FusionModel& model, const std::vector<sim::RgbdFrame>& frames,
                          const std::vector<Eigen::Isometry3d>& poses, const std::vector<Eigen::Vector3d>& truths,
                          double border, std::vector<ScoreSample>* samples) {
  SEEKSIM_THROW_UNLESS(frames.size() == poses.size() && frames.size() == truths.size(), "CountCpt: sizes differ");
  const fusion::FusionDetector detector(model);
  fusion::BayesNet cpt(model.cpt.prior(), model.cpt.laplace());
  for (size_t i = 0; i < frames.size(); ++i) {
    const auto prepared = detector.Prepare(frames[i], poses[i]);
    const double tan_half_fov = std::tan(frames[i].intrinsics.vertical_fov() / 2);
    planner::Region region;
    region.centre = poses[i].translation().head<2>();
    region.half = poses[i].translation().z() * tan_half_fov - border;
    std::vector<planner::Region> units = planner::Split(region, 0.15);
    units.push_back(region);
    for (const planner::Region& unit : units) {
      const detector::fusion::ImageRegion roi = planner::RegionRoi(unit, 0.0, frames[i].intrinsics, poses[i]);
      const bool present = truths[i].allFinite() && unit.Contains(truths[i].head<2>());
      const fusion::SensorScores s = detector.Score(prepared, roi);
      cpt.Count(detector.Discretize(s), present);
      if (samples) samples->push_back({s, present});
    }
  }
  return cpt;
}

GreenBoxTrainingResult TrainGreenBox(const GreenBoxTrainingOptions& o, std::ostream& progress) {
  SEEKSIM_THROW_UNLESS(o.placements >= 1, "--placements = " << o.placements << " must be >= 1");
  SEEKSIM_THROW_UNLESS(!o.luminosities.empty(), "at least one luminosity is needed");
  o.fusion.Validate();
  GreenBoxScene scene = GreenBoxScene::Load();
  std::mt19937_64 rng(o.seed);
  ViewOptions view;
  view.width = o.width;
  view.height = o.height;
  sim::RenderOptions labelled;
  labelled.width = o.width;
  labelled.height = o.height;

  const Eigen::VectorXd home = scene.arm->joint_positions();
  auto move_to = [&](const Eigen::Vector2d& centre, double height) {
    sim::IkOptions ik;
    ik.free_roll = true;
    ik.initial_guesses = {home};
    const sim::IkResult solution = scene.arm->SolveIk(planner::LookDownPose(centre, height, 0.0), ik);
    SEEKSIM_THROW_UNLESS(solution.solved(), "training view " << centre.transpose() << " at " << height << " m: "
                                                             << solution.message);
    scene.arm->MoveTo(solution.q);
  };
  const int camera = scene.world->camera_id(scene.arm->camera());
  // tan of half the hand camera's vertical field of view: a view from h sees h * this on each side.
  const double tan_half_fov = std::tan(0.5 * scene.world->model().cam_fovy[camera] * M_PI / 180);

  GreenBoxTrainingResult result;
  fusion::FusionModel& model = result.model;
  model.seed = o.seed;
  model.options = o.fusion;
  const double half_height = model.box.height / 2;

  // 1. Background: the empty workspace from every view and luminosity.
  scene.RemoveBox();
  std::vector<cv::Mat> empty;
  for (const TrainingView& v : kViews) {
    move_to(v.centre, v.height);
    for (double lum : o.luminosities) {
      labelled.light_scale = lum;
      empty.push_back(scene.renderer->Render(*scene.world, camera, labelled).rgb);
    }
  }
  model.background = fusion::BackgroundModel::Train(empty);
  progress << "background: GMM of " << empty.size() << " empty-workspace images\n";

  // 2. Templates and focal calibration: camera 0.5 m above the box top.
  model.template_distance = 0.5;
  const Eigen::Vector2d spot(0.30, 0.0);
  move_to(spot, model.template_distance + model.box.height);
  labelled.light_scale = 1.0;
  std::vector<cv::Mat> box_rgb, box_masks;
  for (int k = 0; k < 5; ++k) {
    scene.PlaceBox(spot.x(), spot.y(), k * M_PI / 5);
    const sim::RgbdFrame frame = scene.renderer->Render(*scene.world, camera, labelled);
    const cv::Mat mask = BoxMask(*scene.world, frame, scene.box_body);
    const cv::Rect box = cv::boundingRect(mask);
    SEEKSIM_THROW_UNLESS(box.area() > 0, "template view " << k << " does not show the box");
    model.templates_rgb.push_back(frame.rgb(box).clone());
    box_rgb.push_back(frame.rgb);
    box_masks.push_back(mask);
    if (k == 0) {
      // Algorithm 3: F = pixels * distance / width, from the box's long side at a known distance.
      std::vector<cv::Point> pts;
      cv::findNonZero(mask, pts);
      const cv::RotatedRect r = cv::minAreaRect(pts);
      model.focal_px = std::max(r.size.width, r.size.height) * model.template_distance / model.box.length;
    }
  }
  progress << "templates: 5 views from " << model.template_distance << " m; calibrated focal length "
           << model.focal_px << " px\n";

  // 3 and 4: labelled images from the 6 views x luminosities, box present and absent.
  std::vector<sim::RgbdFrame> frames;
  std::vector<Eigen::Isometry3d> poses;
  std::vector<Eigen::Vector3d> truths;  // box centre, or NaN when absent
  for (const TrainingView& v : kViews) {
    move_to(v.centre, v.height);
    const Eigen::Isometry3d X_BC = scene.arm->camera_pose();
    // Placements inside what this view sees (the framed square).
    const double half = v.height * tan_half_fov * 0.9;
    std::uniform_real_distribution<double> dx(-half, half), yaw(-M_PI, M_PI);
    for (double lum : o.luminosities) {
      labelled.light_scale = lum;
      for (int i = 0; i < 2 * o.placements; ++i) {
        const bool present = i < o.placements;
        if (present) {
          scene.PlaceBox(v.centre.x() + dx(rng), v.centre.y() + dx(rng), yaw(rng));
        } else {
          scene.RemoveBox();
        }
        sim::RgbdFrame frame = scene.renderer->Render(*scene.world, camera, labelled);
        if (present) {
          box_rgb.push_back(frame.rgb);
          box_masks.push_back(BoxMask(*scene.world, frame, scene.box_body));
        }
        truths.push_back(present ? scene.BoxCentre() : Eigen::Vector3d::Constant(NAN));
        poses.push_back(X_BC);
        frames.push_back(std::move(frame));
      }
    }
    progress << "view (" << v.centre.x() << ", " << v.centre.y() << ") at " << v.height << " m: "
             << frames.size() << " images so far\n";
  }
  model.colour = fusion::LearnHsvBounds(box_rgb, box_masks);
  (void)half_height;

  model.cpt = CountCpt(model, frames, poses, truths, view.border, &result.samples);
  result.images = static_cast<int>(frames.size());
  return result;
}

std::string FormatScoreQuantiles(const std::vector<ScoreSample>& samples) {
  std::ostringstream os;
  char line[256];
  os << "score quantiles (10% / 50% / 90%)\n";
  for (int s = 0; s < fusion::kNumSensors; ++s) {
    for (int present = 1; present >= 0; --present) {
      std::vector<double> v;
      for (const ScoreSample& x : samples) {
        if (x.present != (present == 1)) continue;
        v.push_back(s == 0 ? x.scores.colour : s == 1 ? x.scores.shape : x.scores.texture);
      }
      if (v.empty()) continue;
      std::sort(v.begin(), v.end());
      auto q = [&](double f) { return v[std::min(v.size() - 1, static_cast<size_t>(f * v.size()))]; };
      std::snprintf(line, sizeof line, "  %-8s O=%c  %.3f / %.3f / %.3f  (n=%zu)\n", fusion::kSensorNames[s],
                    present ? 'T' : 'F', q(0.1), q(0.5), q(0.9), v.size());
      os << line;
    }
  }
  return os.str();
}

std::string FormatCptTables(const fusion::BayesNet& cpt) {
  std::ostringstream os;
  const char* titles[] = {"Table 1: CPT counts for Color matching", "Table 2: CPT counts for Shape matching",
                          "Table 3: CPT counts for Texture matching"};
  const char prefix[] = {'C', 'S', 'T'};
  char line[256];
  for (int s = 0; s < fusion::kNumSensors; ++s) {
    os << titles[s] << "\n";
    std::snprintf(line, sizeof line, "%-8s", "Object");
    os << line;
    for (int l = 0; l < fusion::kNumLevels; ++l) {
      std::snprintf(line, sizeof line, " %c_%-10s", prefix[s], fusion::kLevelNames[l]);
      os << line;
    }
    os << "\n";
    for (int o = 1; o >= 0; --o) {
      std::snprintf(line, sizeof line, "%-8s", o ? "T" : "F");
      os << line;
      for (int l = 0; l < fusion::kNumLevels; ++l) {
        std::snprintf(line, sizeof line, " %12.0f", cpt.counts()[s][o][l]);
        os << line;
      }
      os << "\n";
    }
    os << "\n";
  }
  return os.str();
}

}  // namespace seeksim::scenarios
