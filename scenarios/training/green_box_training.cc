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

namespace {

// Seed 001 section 6's training, step by step, in the ST12 scene.
class Trainer {
 public:
  Trainer(const GreenBoxTrainingOptions& o, std::ostream& progress)
      : o_(o), progress_(progress), scene_(GreenBoxScene::Load()), rng_(o.seed), home_(scene_.arm->joint_positions()),
        camera_(scene_.world->camera_id(scene_.arm->camera())) {
    labelled_.width = o.width;
    labelled_.height = o.height;
    model().seed = o.seed;
    model().options = o.fusion;
  }

  GreenBoxTrainingResult Run() {
    Background();
    Templates();
    LabelledImages();
    model().colour = fusion::LearnHsvBounds(box_rgb_, box_masks_);
    ViewOptions view;
    view.width = o_.width;
    view.height = o_.height;
    result_.model.cpt = CountCpt(model(), frames_, poses_, truths_, view.border, &result_.samples);
    result_.images = static_cast<int>(frames_.size());
    return std::move(result_);
  }

 private:
  fusion::FusionModel& model() { return result_.model; }

  // The hand camera straight down at `centre` from `height` (free roll).
  void MoveTo(const Eigen::Vector2d& centre, double height) {
    sim::IkOptions ik;
    ik.free_roll = true;
    ik.initial_guesses = {home_};
    const sim::IkResult solution = scene_.arm->SolveIk(planner::LookDownPose(centre, height, 0.0), ik);
    SEEKSIM_THROW_UNLESS(solution.solved(), "training view " << centre.transpose() << " at " << height << " m: " << solution.message);
    scene_.arm->MoveTo(solution.q);
  }

  sim::RgbdFrame Render() { return scene_.renderer->Render(*scene_.world, camera_, labelled_); }

  // 1. Background: the empty workspace from every view and luminosity.
  void Background() {
    scene_.RemoveBox();
    std::vector<cv::Mat> empty;
    for (const TrainingView& v : kViews) {
      MoveTo(v.centre, v.height);
      for (double lum : o_.luminosities) {
        labelled_.light_scale = lum;
        empty.push_back(Render().rgb);
      }
    }
    model().background = fusion::BackgroundModel::Train(empty);
    progress_ << "background: GMM of " << empty.size() << " empty-workspace images\n";
  }

  // 2. Templates and focal calibration: camera 0.5 m above the box top.
  void Templates() {
    fusion::FusionModel& m = model();
    m.template_distance = 0.5;
    const Eigen::Vector2d spot(0.30, 0.0);
    MoveTo(spot, m.template_distance + m.box.height);
    labelled_.light_scale = 1.0;
    for (int k = 0; k < 5; ++k) {
      scene_.PlaceBox(spot.x(), spot.y(), k * M_PI / 5);
      const sim::RgbdFrame frame = Render();
      const cv::Mat mask = BoxMask(*scene_.world, frame, scene_.box_body);
      const cv::Rect box = cv::boundingRect(mask);
      SEEKSIM_THROW_UNLESS(box.area() > 0, "template view " << k << " does not show the box");
      m.templates_rgb.push_back(frame.rgb(box).clone());
      box_rgb_.push_back(frame.rgb);
      box_masks_.push_back(mask);
      if (k == 0) {
        // Algorithm 3: F = pixels * distance / width, from the box's long side at a known distance.
        std::vector<cv::Point> pts;
        cv::findNonZero(mask, pts);
        const cv::RotatedRect r = cv::minAreaRect(pts);
        m.focal_px = std::max(r.size.width, r.size.height) * m.template_distance / m.box.length;
      }
    }
    progress_ << "templates: 5 views from " << m.template_distance << " m; calibrated focal length " << m.focal_px << " px\n";
  }

  // 3 and 4: labelled images from the 6 views x luminosities, box present and absent.
  void LabelledImages() {
    // tan of half the hand camera's vertical field of view: a view from h sees h * this on each side.
    const double tan_half_fov = std::tan(0.5 * scene_.world->model().cam_fovy[camera_] * M_PI / 180);
    for (const TrainingView& v : kViews) {
      MoveTo(v.centre, v.height);
      const Eigen::Isometry3d X_BC = scene_.arm->camera_pose();
      // Placements inside what this view sees (the framed square).
      const double half = v.height * tan_half_fov * 0.9;
      std::uniform_real_distribution<double> dx(-half, half), yaw(-M_PI, M_PI);
      for (double lum : o_.luminosities) {
        labelled_.light_scale = lum;
        for (int i = 0; i < 2 * o_.placements; ++i) {
          const bool present = i < o_.placements;
          if (present) {
            scene_.PlaceBox(v.centre.x() + dx(rng_), v.centre.y() + dx(rng_), yaw(rng_));
          } else {
            scene_.RemoveBox();
          }
          sim::RgbdFrame frame = Render();
          if (present) {
            box_rgb_.push_back(frame.rgb);
            box_masks_.push_back(BoxMask(*scene_.world, frame, scene_.box_body));
          }
          truths_.push_back(present ? scene_.BoxCentre() : Eigen::Vector3d::Constant(NAN));
          poses_.push_back(X_BC);
          frames_.push_back(std::move(frame));
        }
      }
      progress_ << "view (" << v.centre.x() << ", " << v.centre.y() << ") at " << v.height << " m: " << frames_.size()
                << " images so far\n";
    }
  }

  const GreenBoxTrainingOptions& o_;
  std::ostream& progress_;
  GreenBoxScene scene_;
  std::mt19937_64 rng_;
  const Eigen::VectorXd home_;
  const int camera_;
  sim::RenderOptions labelled_;
  GreenBoxTrainingResult result_;
  std::vector<cv::Mat> box_rgb_, box_masks_;      // the box's pixels (labels: training only)
  std::vector<sim::RgbdFrame> frames_;
  std::vector<Eigen::Isometry3d> poses_;
  std::vector<Eigen::Vector3d> truths_;           // box centre, or NaN when absent
};

}  // namespace

GreenBoxTrainingResult TrainGreenBox(const GreenBoxTrainingOptions& o, std::ostream& progress) {
  SEEKSIM_THROW_UNLESS(o.placements >= 1, "--placements = " << o.placements << " must be >= 1");
  SEEKSIM_THROW_UNLESS(!o.luminosities.empty(), "at least one luminosity is needed");
  o.fusion.Validate();
  return Trainer(o, progress).Run();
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
