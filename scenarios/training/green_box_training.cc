#include "scenarios/training/green_box_training.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "detector/fusion/paper_colour.h"
#include "detector/fusion/texture_sensor.h"
#include "scenarios/experiments/view_options.h"
#include "planner/region.h"
#include "scenarios/setup/green_box_layout.h"
#include "scenarios/setup/green_box_setup.h"
#include "scenarios/training/training_tables.h"
#include "sim/check.h"
#include "sim/ground_truth.h"
#include "sim/lens_distortion.h"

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

// Where `body` (a child of the world) shows in a labelled frame.
cv::Mat BodyMask(const sim::World& world, const sim::RgbdFrame& frame, int body) {
  for (const sim::VisibleTruth& v : sim::VisibleObjects(world, frame)) {
    if (v.object.body == body) return v.mask;
  }
  return cv::Mat::zeros(frame.rgb.size(), CV_8UC1);
}

}  // namespace

GreenBoxTrainingOptions GreenBoxTrainingOptions::ForProfile(fusion::DetectorProfile profile) {
  GreenBoxTrainingOptions o;
  o.profile = profile;
  if (profile == fusion::DetectorProfile::kPaper) {
    o.laplace = 0;
    o.lookalike_rate = 0;
    o.lookalike_share = 0;
    o.occluder_rate = 0;
    o.fusion.partial_below = 0;
  }
  return o;
}

void GreenBoxTrainingOptions::Validate() const {
  SEEKSIM_THROW_UNLESS(samples_per_class >= 10 && samples_per_class <= 1000000,
                       "--samples-per-class = " << samples_per_class << " must be in [10, 1000000]");
  SEEKSIM_THROW_UNLESS(!luminosities.empty(), "at least one luminosity is needed");
  for (const std::string& f : floors) {
    SEEKSIM_THROW_UNLESS(std::find(FloorKinds().begin(), FloorKinds().end(), f) != FloorKinds().end(),
                         "--floors: '" << f << "' is not a floor the scene has (beige, wood, carpet, lino, pattern)");
  }
  for (double l : luminosities) SEEKSIM_THROW_UNLESS(l > 0 && l <= 4, "luminosity " << l << " must be in (0, 4]");
  SEEKSIM_THROW_UNLESS(std::isfinite(laplace) && laplace >= 0, "--laplace = " << laplace << " must be >= 0");
  SEEKSIM_THROW_UNLESS(lookalike_rate >= 0 && lookalike_rate <= 1, "lookalike_rate = " << lookalike_rate << " must be in [0, 1]");
  SEEKSIM_THROW_UNLESS(lookalike_share >= 0 && lookalike_share < 1, "lookalike_share = " << lookalike_share << " must be in [0, 1)");
  SEEKSIM_THROW_UNLESS(lookalike_share == 0 || lookalike_rate > 0,
                       "lookalike_share = " << lookalike_share << " needs look-alikes in view (lookalike_rate = 0)");
  SEEKSIM_THROW_UNLESS(occluder_rate >= 0 && occluder_rate <= 1, "occluder_rate = " << occluder_rate << " must be in [0, 1]");
  SEEKSIM_THROW_UNLESS(min_visible_fraction >= 0 && min_visible_fraction <= 1,
                       "min_visible_fraction = " << min_visible_fraction << " must be in [0, 1]");
  SEEKSIM_THROW_UNLESS(present_rate > 0 && present_rate < 1, "present_rate = " << present_rate << " must be in (0, 1)");
  noise.Validate();
  fusion.Validate();
}

namespace {

constexpr double kTemplateDistance = 0.5;  // m, camera to box top in the template views
constexpr double kMinTemplateFacePx = 48;  // the box's long side there, in pixels, below which ORB finds too little

// Seed 001 section 6's training, step by step, in the ST12 scene.
class Trainer {
 public:
  Trainer(const GreenBoxTrainingOptions& o, std::ostream& progress)
      : o_(o), progress_(progress), scene_(GreenBoxScene::Load()), rng_(o.seed), home_(scene_.arm->joint_positions()),
        camera_(scene_.world->camera_id(scene_.arm->camera())),
        tan_half_fov_(std::tan(0.5 * scene_.world->model().cam_fovy[camera_] * M_PI / 180)) {
    labelled_.width = o.width;
    labelled_.height = o.height;
    // The templates are the box's top face 0.5 m away; too few pixels there and ORB finds no keypoints
    // (say so now, not after the background images).
    const double face_px = model().box.length * 0.5 * o.height / tan_half_fov_ / kTemplateDistance;
    SEEKSIM_THROW_UNLESS(face_px >= kMinTemplateFacePx,
                         "train-cpt: at " << o.width << " x " << o.height << " the box's top face spans " << std::lround(face_px)
                                          << " px in the template views (" << kTemplateDistance << " m away); the shape and texture "
                                          << "templates need at least " << kMinTemplateFacePx << " px: use --height >= "
                                          << std::lround(std::ceil(o.height * kMinTemplateFacePx / face_px)));
    model().profile = o.profile;
    model().seed = o.seed;
    model().options = o.fusion;
    model().cpt = fusion::BayesNet(0.5, o.laplace);
  }

  GreenBoxTrainingResult Run() {
    Background();
    Templates();
    ColourImages();
    if (paper()) {
      const fusion::PaperColourModel svm = fusion::LearnPaperColour(box_rgb_, box_masks_, o_.seed);
      model().colour = svm.bounds;
      progress_ << "colour: SVM on the box's and the background's pixels, training accuracy " << svm.training_accuracy << ", "
                << svm.support_vectors << " support vectors\n";
    } else {
      model().colour = fusion::LearnHsvBounds(box_rgb_, box_masks_);
    }
    Samples();
    model().options = LearnCutoffs(result_.samples, model().options);
    model().cpt = CountSamples(model(), result_.samples, o_.laplace);
    LearnOrder();
    return std::move(result_);
  }

 private:
  fusion::FusionModel& model() { return result_.model; }
  bool paper() const { return o_.profile == fusion::DetectorProfile::kPaper; }

  // 6. The order the sensors read in (Algorithm 2 on the samples' levels and measured times).
  void LearnOrder() {
    model().sensor_order = LearnSampleSensorOrder(model(), result_.samples);
    progress_ << FormatSensorOrder(model().sensor_order);
  }

  // The hand camera straight down at `centre` from `height` (free roll).
  void MoveTo(const Eigen::Vector2d& centre, double height) {
    sim::IkOptions ik;
    ik.free_roll = true;
    ik.initial_guesses = {home_};
    const sim::IkResult solution = scene_.arm->SolveIk(planner::LookDownPose(centre, height, 0.0), ik);
    SEEKSIM_THROW_UNLESS(solution.solved(), "training view " << centre.transpose() << " at " << height << " m: " << solution.message);
    scene_.arm->MoveTo(solution.q);
  }

  // A frame as the detector sees the hand camera's: rendered with labels (training only), with the
  // camera's noise, undistorted with its calibration.
  sim::RgbdFrame Render() {
    sim::RgbdFrame frame = scene_.renderer->Render(*scene_.world, camera_, labelled_);
    if (o_.noise.enabled()) sim::ApplySensorNoise(o_.noise, rng_, frame);
    return sim::Undistorted(frame);
  }

  // 1. Background: the empty workspace from every view and luminosity.
  void Background() {
    scene_.RemoveBox();
    std::vector<cv::Mat> empty;
    const std::vector<std::string> floors = o_.floors.empty() ? std::vector<std::string>{""} : o_.floors;
    for (const TrainingView& v : kViews) {
      MoveTo(v.centre, v.height);
      for (double lum : o_.luminosities) {
        labelled_.light_scale = lum;
        for (const std::string& floor : floors) {
          scene_.SetFloor(floor);
          empty.push_back(Render().rgb);
        }
      }
    }
    scene_.SetFloor("");
    if (paper()) {
      fusion::PaperBackgroundOptions b;
      b.seed = static_cast<unsigned>(o_.seed);
      model().paper_background = fusion::PaperBackground::Train(empty, b);
      progress_ << "background: equation 4's GMM over RGB of " << empty.size() << " empty-workspace images\n";
    } else {
      model().background = fusion::BackgroundModel::Train(empty);
      progress_ << "background: GMM of " << empty.size() << " empty-workspace images\n";
    }
  }

  // 2. Templates and focal calibration: camera 0.5 m above the box top. Five views of the box at
  // other yaws and offsets in the image, each top face rectified (ground truth places it) to the
  // canonical face of 1.25 px per mm.
  void Templates() {
    fusion::FusionModel& m = model();
    m.template_distance = kTemplateDistance;
    const Eigen::Vector2d spot(0.30, 0.0);
    MoveTo(spot, m.template_distance + m.box.height);
    const Eigen::Isometry3d X_BC = scene_.arm->camera_pose();
    labelled_.light_scale = 1.0;
    const cv::Size face(static_cast<int>(std::lround(m.box.length * 1250)), static_cast<int>(std::lround(m.box.width * 1250)));
    const Eigen::Vector2d offsets[] = {{0, 0}, {0.06, 0.04}, {-0.06, 0.04}, {0.06, -0.04}, {-0.06, -0.04}};
    for (int k = 0; k < 5; ++k) {
      const Eigen::Vector2d at = spot + offsets[k];
      scene_.PlaceBox(at.x(), at.y(), k * M_PI / 5);
      const sim::RgbdFrame frame = Render();
      const cv::Mat mask = BodyMask(*scene_.world, frame, scene_.box_body);
      SEEKSIM_THROW_UNLESS(cv::countNonZero(mask) > 0, "template view " << k << " does not show the box");
      const fusion::BoxPose truth{scene_.BoxCentre(), scene_.BoxYaw()};
      std::array<cv::Point2d, 4> corners;
      const auto top = fusion::TopFaceCorners(truth, m.box);
      for (int c = 0; c < 4; ++c) {
        const auto uv = frame.intrinsics.Project(X_BC.inverse() * top[c]);
        SEEKSIM_THROW_UNLESS(uv.has_value(), "template view " << k << ": the box is behind the camera");
        corners[c] = cv::Point2d(uv->x(), uv->y());
      }
      m.templates_rgb.push_back(fusion::RectifyFace(frame.rgb, corners, face));
      box_rgb_.push_back(frame.rgb);
      box_masks_.push_back(mask);
      if (k == 0) {
        // Algorithm 3: F = pixels * distance / length, from the box's long side at a known distance.
        std::vector<cv::Point> pts;
        cv::findNonZero(mask, pts);
        const cv::RotatedRect r = cv::minAreaRect(pts);
        m.focal_px = std::max(r.size.width, r.size.height) * m.template_distance / m.box.length;
      }
    }
    progress_ << "templates: 5 rectified top faces (" << face.width << " x " << face.height << " px) from "
              << m.template_distance << " m; calibrated focal length " << m.focal_px << " px\n";
  }

  // A random spot clear of the clutter within `half` of the view's centre (the region the view frames:
  // v.height * tan(fovy / 2) - border), or nullopt after 50 draws. Objects placed since the last
  // RemoveBox / RemoveLookalikes count as clutter.
  std::optional<Eigen::Vector2d> SpotInView(const TrainingView& v, double half, int moving) {
    std::uniform_real_distribution<double> d(-half, half);
    for (int attempt = 0; attempt < 50; ++attempt) {
      const Eigen::Vector2d p = v.centre + Eigen::Vector2d(d(rng_), d(rng_));
      if (scene_.Clear(p, 0.09, moving)) return p;  // the moving object's own half diagonal and a gap
    }
    return std::nullopt;
  }
  // How much of the box's silhouette (in the image) the frame shows: the bench may hide part of it.
  double VisibleFraction(const sim::RgbdFrame& frame) const {
    const fusion::BoxPose truth{scene_.BoxCentre(), scene_.BoxYaw()};
    std::vector<cv::Point> polygon;
    for (const cv::Point2d& p : fusion::ProjectSilhouette(truth, result_.model.box, scene_.arm->camera_pose(), frame.intrinsics)) {
      polygon.emplace_back(cvRound(p.x), cvRound(p.y));
    }
    cv::Mat silhouette = cv::Mat::zeros(frame.rgb.size(), CV_8UC1);
    if (polygon.size() >= 3) cv::fillConvexPoly(silhouette, polygon, cv::Scalar(255));
    const int whole = cv::countNonZero(silhouette);
    return whole > 0 ? cv::countNonZero(BodyMask(*scene_.world, frame, scene_.box_body)) / static_cast<double>(whole) : 0.0;
  }
  // How much of `body`'s silhouette (drawn alone) the frame shows.
  double ShownFraction(const sim::RgbdFrame& frame, int body) const {
    const mjModel& m = scene_.world->model();
    std::vector<int> geoms;
    for (int g = 0; g < m.ngeom; ++g) {
      if (m.body_rootid[m.geom_bodyid[g]] == body) geoms.push_back(g);
    }
    const cv::Mat whole = scene_.renderer->RenderSilhouette(*scene_.world, camera_, frame.rgb.cols, frame.rgb.rows,
                                                            cv::Rect(0, 0, frame.rgb.cols, frame.rgb.rows), geoms);
    const int n = cv::countNonZero(whole);
    return n > 0 ? cv::countNonZero(BodyMask(*scene_.world, frame, body)) / static_cast<double>(n) : 0.0;
  }
  double FramedHalf(const TrainingView& v) const { return v.height * tan_half_fov_ - ViewOptions{}.border; }

  // 3. The box's colours: one image with the box in view per view and luminosity.
  void ColourImages() {
    std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
    for (const TrainingView& v : kViews) {
      MoveTo(v.centre, v.height);
      for (double lum : o_.luminosities) {
        labelled_.light_scale = lum;
        scene_.RemoveBox();
        const Eigen::Vector2d p = SpotInView(v, FramedHalf(v), scene_.box_body).value_or(v.centre);
        scene_.PlaceBox(p.x(), p.y(), yaw(rng_));
        const sim::RgbdFrame frame = Render();
        box_rgb_.push_back(frame.rgb);
        box_masks_.push_back(BodyMask(*scene_.world, frame, scene_.box_body));
      }
    }
  }

  // One labelled image: the box in view or away, and look-alikes in view of some.
  Eigen::Vector3d LayOut(const TrainingView& v) {
    std::uniform_real_distribution<double> unit(0, 1), yaw(-M_PI, M_PI);
    scene_.RemoveBox();
    scene_.RemoveLookalikes();
    if (!o_.floors.empty()) scene_.SetFloor(o_.floors[std::uniform_int_distribution<size_t>(0, o_.floors.size() - 1)(rng_)]);
    lookalikes_.clear();
    lookalike_bodies_.clear();
    benched_ = -1;
    Eigen::Vector3d truth = Eigen::Vector3d::Constant(NAN);
    if (unit(rng_) < o_.present_rate) {
      if (const auto p = SpotInView(v, FramedHalf(v), scene_.box_body)) {
        scene_.PlaceBox(p->x(), p->y(), yaw(rng_));
        truth = scene_.BoxCentre();
      }
    }
    if (unit(rng_) < o_.lookalike_rate) {
      std::vector<std::string> kinds = LookalikeKinds();
      std::shuffle(kinds.begin(), kinds.end(), rng_);
      const int n = std::uniform_int_distribution<int>(1, static_cast<int>(kinds.size()))(rng_);
      for (int k = 0; k < n; ++k) {
        const int body = scene_.lookalike_bodies.at(kinds[k]);
        if (const auto p = SpotInView(v, v.height * tan_half_fov_, body)) {
          scene_.PlaceLookalike(kinds[k], p->x(), p->y(), yaw(rng_));
          lookalikes_.push_back(*p);
          lookalike_bodies_.push_back(body);
        }
      }
    }
    // The bench: over part of the box (as green_box_occluded puts it); without the box, over part of a
    // look-alike (a half-hidden look-alike is the partial view's hard negative, as a half-hidden box
    // is its positive), or standing in view.
    scene_.RemoveOccluder();
    if (unit(rng_) < o_.occluder_rate) {
      std::optional<Eigen::Vector2d> at;
      if (truth.allFinite()) at = truth.head<2>() + BenchOffset(rng_);
      else if (!lookalikes_.empty()) at = lookalikes_.front() + BenchOffset(rng_), benched_ = lookalike_bodies_.front();
      else at = SpotInView(v, FramedHalf(v), scene_.occluder_body);
      if (at) scene_.PlaceOccluder(at->x(), at->y(), yaw(rng_));
    }
    return truth;
  }

  // 4. Region samples until each class has samples_per_class, lookalike_share of the absent ones with a
  // look-alike (or 40x that many images were taken).
  void Samples() {
    const fusion::FusionDetector detector(model());
    const double border = ViewOptions{}.border;
    const int n = o_.samples_per_class, lums = static_cast<int>(o_.luminosities.size());
    const int with_lookalike = static_cast<int>(std::lround(o_.lookalike_share * n));
    std::vector<ScoreSample> present, lookalike, other;
    auto enough = [&] {
      return static_cast<int>(present.size()) >= n && static_cast<int>(lookalike.size()) >= with_lookalike &&
             static_cast<int>(other.size()) >= n - with_lookalike;
    };
    int last_percent = -1;
    for (int i = 0; !enough() && i < 40 * n; ++i) {
      const TrainingView& v = kViews[(i / lums) % 6];
      if (i % lums == 0) MoveTo(v.centre, v.height);
      labelled_.light_scale = o_.luminosities[i % lums];
      const Eigen::Vector3d truth = LayOut(v);
      const sim::RgbdFrame frame = Render();
      const bool shows = !truth.allFinite() || VisibleFraction(frame) >= o_.min_visible_fraction;
      std::vector<Eigen::Vector2d> hidden;  // a look-alike the bench hides as much as a box left out
      if (benched_ >= 0 && ShownFraction(frame, benched_) < o_.min_visible_fraction) hidden.push_back(lookalikes_.front());
      for (const ScoreSample& x : ScoreUnits(detector, frame, scene_.arm->camera_pose(), truth, border, lookalikes_, shows, hidden)) {
        (x.present ? present : x.lookalike ? lookalike : other).push_back(x);
      }
      ++result_.images;
      const double filled = std::min({1.0, present.size() / double(n), other.size() / double(n - with_lookalike),
                                      with_lookalike ? lookalike.size() / double(with_lookalike) : 1.0});
      const int percent = static_cast<int>(100 * filled);
      if (percent / 10 != last_percent / 10) {
        last_percent = percent;
        progress_ << "region samples: " << present.size() << " present, " << lookalike.size() << " absent with a look-alike, "
                  << other.size() << " other absent after " << result_.images << " images (" << percent << "%)\n";
      }
    }
    SEEKSIM_THROW_UNLESS(enough(), "training: " << present.size() << " present, " << lookalike.size() << " look-alike and "
                                                << other.size() << " other absent samples after " << result_.images
                                                << " images; " << n << " present and " << n << " absent (" << with_lookalike
                                                << " with a look-alike) are needed");
    result_.present_seen = static_cast<int>(present.size());
    result_.absent_seen = static_cast<int>(lookalike.size() + other.size());
    result_.lookalike_seen = static_cast<int>(lookalike.size());
    Take(present, n);
    Take(lookalike, with_lookalike);
    Take(other, n - with_lookalike);
  }

  // `count` of `samples`, chosen by a seeded shuffle, into the balanced set.
  void Take(std::vector<ScoreSample>& samples, int count) {
    std::shuffle(samples.begin(), samples.end(), rng_);
    result_.samples.insert(result_.samples.end(), samples.begin(), samples.begin() + count);
  }

  const GreenBoxTrainingOptions& o_;
  std::ostream& progress_;
  GreenBoxScene scene_;
  std::mt19937_64 rng_;
  const Eigen::VectorXd home_;
  const int camera_;
  const double tan_half_fov_;  // a view from h sees h * this on each side
  sim::RenderOptions labelled_;
  GreenBoxTrainingResult result_;
  std::vector<cv::Mat> box_rgb_, box_masks_;      // the box's pixels (labels: training only)
  std::vector<Eigen::Vector2d> lookalikes_;        // the look-alikes of the image being laid out
  std::vector<int> lookalike_bodies_;              // and their bodies
  int benched_ = -1;                               // the look-alike body the bench is over, if any
};

}  // namespace

GreenBoxTrainingResult TrainGreenBox(const GreenBoxTrainingOptions& o, std::ostream& progress) {
  o.Validate();
  return Trainer(o, progress).Run();
}

}  // namespace seeksim::scenarios
