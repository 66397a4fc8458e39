#include "scenarios/trials/arm_region_analyzer.h"

#include <chrono>
#include <cmath>

#include "sim/check.h"
#include "sim/fault_injection.h"
#include "sim/stopwatch.h"

namespace seeksim::scenarios {

using planner::LookDownPose;

ArmRegionAnalyzer::ArmRegionAnalyzer(sim::World& world, sim::Arm& arm, sim::Renderer& renderer,
                                     const detector::fusion::FusionDetector* detector, double floor_z,
                                     ViewOptions options)
    : world_(&world), arm_(&arm), renderer_(&renderer), detector_(detector), floor_z_(floor_z),
      stated_accuracy_{options.motion.pose_error_position, options.motion.pose_error_angle},
      options_(std::move(options)), rng_(options_.seed) {
  // The pose the arm starts in is a good starting guess for every view.
  options_.ik.initial_guesses.push_back(arm.joint_positions());
  options_.noise.Validate();
  options_.faults.Validate("view faults");
  // Luminosity and the arm's pose error compound what the options already set.
  options_.light_scale *= options_.faults.luminosity;
  options_.motion.pose_error_position =
      std::hypot(options_.motion.pose_error_position, options_.faults.arm_position_mm / 1000);
  options_.motion.pose_error_angle = std::hypot(options_.motion.pose_error_angle, options_.faults.arm_angle_deg * M_PI / 180);
  SEEKSIM_THROW_UNLESS(options_.min_height > 0 && options_.min_height <= options_.max_height,
                       "view heights [" << options_.min_height << ", " << options_.max_height << "] are invalid");
}

Eigen::Isometry3d ArmRegionAnalyzer::ViewPose(const Eigen::Vector2d& centre, double height) const {
  // Optical z straight down; the roll is left to IK (free roll).
  return LookDownPose(centre, height, floor_z_);
}

sim::CameraIntrinsics ArmRegionAnalyzer::Intrinsics() const {
  return sim::CameraIntrinsics::FromFovy(world_->model().cam_fovy[world_->camera_id(arm_->camera())] * M_PI / 180,
                                         options_.width, options_.height);
}

double ArmRegionAnalyzer::ViewHeight(const Region& region) const {
  const double h = (region.max_half() + options_.border) / std::tan(Intrinsics().vertical_fov() / 2);
  return std::clamp(h, options_.min_height, options_.max_height);
}

double ArmRegionAnalyzer::FramingHeight(const Region& region, const Eigen::Isometry3d& X_BC) const {
  const sim::CameraIntrinsics K = Intrinsics();
  const Eigen::Vector2d half = region.half + Eigen::Vector2d::Constant(options_.border);
  // The region's half extents along the image's u and v axes (the camera's x and y, in the floor plane).
  auto extent = [&](const Eigen::Vector3d& axis) { return half.x() * std::abs(axis.x()) + half.y() * std::abs(axis.y()); };
  const double along_u = extent(X_BC.linear().col(0)), along_v = extent(X_BC.linear().col(1));
  const double h = std::max(along_u * K.fx / (0.5 * K.width), along_v * K.fy / (0.5 * K.height));
  return std::clamp(h, options_.min_height, options_.max_height);
}

sim::IkResult ArmRegionAnalyzer::Reach(const Eigen::Vector2d& centre, double height) const {
  sim::IkOptions ik = options_.ik;
  ik.free_roll = true;
  sim::IkResult solution;
  for (double h = height; h >= options_.min_height - 1e-9; h -= 0.05) {
    solution = arm_->SolveIk(ViewPose(centre, h), ik);
    if (solution.solved()) break;
  }
  return solution;
}

ArmRegionAnalyzer::Shot ArmRegionAnalyzer::Capture(const Eigen::Vector2d& centre, double height, const Region* framed) {
  Shot shot;
  const Eigen::Vector3d before = arm_->camera_pose().translation();
  sim::IkResult solution = Reach(centre, height);
  if (solution.solved() && framed) {
    // The roll the IK chose decides how much of the image the region spans: frame it at that roll.
    const double h = FramingHeight(*framed, arm_->CameraPoseAt(solution.q));
    if (std::abs(h - height) > 0.01) {
      const sim::IkResult framing = Reach(centre, h);
      if (framing.solved()) solution = framing;
    }
  }
  if (!solution.solved()) {
    shot.message = "view above (" + std::to_string(centre.x()) + ", " + std::to_string(centre.y()) + ") " +
                   solution.message;
    return shot;
  }
  sim::MotionOptions motion = options_.motion;
  motion.seed = rng_();
  const sim::MotionResult moved = arm_->MoveTo(solution.q, motion);
  shot.time_s = moved.duration;
  shot.travel_m = (moved.X_BC_achieved.translation() - before).norm();
  if (!moved.settled()) {
    shot.message = "arm did not settle within " + std::to_string(motion.timeout) + " s";
    return shot;
  }
  sim::RenderOptions render;
  render.width = options_.width;
  render.height = options_.height;
  render.labels = false;                                // the detector never reads labels
  render.depth = options_.sensor != CameraSensor::kColour;  // a colour camera measures no depth
  render.light_scale = options_.light_scale;
  shot.frame = renderer_->Render(*world_, world_->camera_id(arm_->camera()), render);
  if (options_.noise.enabled()) sim::ApplySensorNoise(options_.noise, rng_, shot.frame);
  sim::ApplyFrameFaults(options_.faults, rng_, shot.frame);
  ++snapshots_;
  if (sim::DrawDroppedFrame(options_.faults, rng_)) {
    shot.lost = true;
    shot.message = "frame lost (injected fault)";
    return shot;
  }
  shot.X_BC_reported = moved.X_BC_reported;
  shot.ok = true;
  return shot;
}

detector::fusion::FusionDetector::Prepared ArmRegionAnalyzer::Prepare(const Shot& shot) {
  sim::MaybeThrowDetectorFault(options_.faults, rng_);
  auto prepared = detector_->Prepare(shot.frame, shot.X_BC_reported, stated_accuracy_);
  if (!options_.ordered_sensors) detector_->ReadAll(prepared);
  return prepared;
}

RegionAnalysis ArmRegionAnalyzer::DoAnalyze(const Region& region, const detector::fusion::Settle& settle) {
  SEEKSIM_THROW_UNLESS(detector_ || judge_, "ArmRegionAnalyzer: neither the fusion detector nor a judge to ask");
  look_.reset();
  auto look = std::make_unique<Look>();
  RegionAnalysis a;
  Shot& shot = look->shot;
  shot = Capture(region.centre, ViewHeight(region), &region);
  a.time_s = shot.time_s;
  a.travel_m = shot.travel_m;
  if (!shot.ok) {
    a.lost = shot.lost;
    a.message = shot.message;
    return a;
  }
  try {
    if (judge_) {
      // A user's detector in place of the fusion one: the injected detector fault drawn first, as there.
      sim::MaybeThrowDetectorFault(options_.faults, rng_);
      const RegionVerdict v = AskJudge(shot, region);
      a.evidence = v.evidence;
      a.location = v.location;
      a.captured = true;
      look_ = std::move(look);
      return a;
    }
    const auto t0 = std::chrono::steady_clock::now();
    look->prepared = Prepare(shot);
    const detector::fusion::ImageRegion roi = RegionRoi(region, floor_z_, shot.frame.intrinsics, shot.X_BC_reported, options_.catch_margin);
    const auto judged = detector_->Judge(*look->prepared, roi, options_.ordered_sensors ? settle : detector::fusion::Settle{});
    a.scores = judged.scores;
    a.evidence = judged.evidence;
    if (judged.candidate) a.location = detector_->Locate(*look->prepared, look->prepared->candidates[*judged.candidate]);
    settled_early_ += judged.settled != detector::fusion::Settled::kOpen;
    detection_s_ += sim::SecondsSince(t0);
  } catch (const sim::InjectedFault& e) {
    // An injected detector fault is a failed view, recorded with its reason, not the end of the
    // search; any other exception is a bug or a bad input and ends the trial as an error.
    RegionAnalysis failed;
    failed.time_s = a.time_s;
    failed.travel_m = a.travel_m;
    failed.lost = true;
    failed.message = std::string("detector failed: ") + e.what();
    return failed;
  }
  a.captured = true;
  look_ = std::move(look);
  return a;
}

std::vector<detector::fusion::Evidence> ArmRegionAnalyzer::DoChildEvidence(const std::vector<Region>& children) {
  std::vector<detector::fusion::Evidence> evidence;
  if (!look_) return evidence;
  if (judge_) {
    for (const Region& child : children) evidence.push_back(AskJudge(look_->shot, child).evidence);
    return evidence;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Shot& shot = look_->shot;
  for (const Region& child : children) {
    const detector::fusion::ImageRegion roi = RegionRoi(child, floor_z_, shot.frame.intrinsics, shot.X_BC_reported, options_.catch_margin);
    evidence.push_back(detector_->Judge(*look_->prepared, roi).evidence);
  }
  detection_s_ += sim::SecondsSince(t0);
  return evidence;
}

planner::Refinement ArmRegionAnalyzer::DoRefine(const detector::fusion::BoxEstimate& estimate,
                                                const std::vector<Region>& approach, int max_snapshots,
                                                const detector::fusion::Settle& settle) {
  planner::Refinement r;
  r.estimate = estimate;
  if (judge_) {
    // A user's detector: each approach view's verdict about the region about the estimate multiplies
    // in, and its latest location is the estimate.
    for (size_t i = 0; i < approach.size() && r.snapshots < max_snapshots; ++i) {
      Region framed = approach[i];
      framed.centre = r.estimate->centre_B.head<2>();
      const Shot shot = Capture(framed.centre, ViewHeight(framed), &framed);
      r.time_s += shot.time_s;
      r.travel_m += shot.travel_m;
      if (!shot.ok && !shot.lost) continue;
      ++r.snapshots;
      if (!shot.ok) continue;
      try {
        sim::MaybeThrowDetectorFault(options_.faults, rng_);
        const RegionVerdict v = AskJudge(shot, framed);
        r.evidence *= v.evidence;
        if (v.location) r.estimate = v.location;
      } catch (const sim::InjectedFault&) {
        continue;
      }
    }
    return r;
  }
  // Approach: views straight above the current estimate, each framing the next region of the approach
  // (closer each time, down to MAXDEPTH's regions). Each view's fused evidence about the object at the
  // estimate multiplies in (the second look); the pose is fitted to the FOUND view and every approach
  // view together (least squares over all of them). A view reads only what choosing its candidate
  // needs (the colour fit is the pose); with the sensor order, the views' other sensors are read at
  // the end, in order across every view, until the search's verdict on their product is settled.
  std::vector<detector::fusion::FusionDetector::View> views;  // each owns its snapshot until its sensors are read
  std::vector<detector::fusion::BoxObservation> seen_on_approach;
  for (size_t i = 0; i < approach.size(); ++i) {
    if (r.snapshots >= max_snapshots) break;
    Region framed = approach[i];
    framed.centre = r.estimate->centre_B.head<2>();
    auto look = std::make_unique<Look>();
    look->shot = Capture(framed.centre, ViewHeight(framed), &framed);
    const Shot& shot = look->shot;
    r.time_s += shot.time_s;
    r.travel_m += shot.travel_m;
    if (!shot.ok && !shot.lost) continue;
    ++r.snapshots;  // a lost frame was taken all the same
    if (!shot.ok) continue;
    try {
      Region near;  // the estimate's surroundings, not any green blob in the view
      near.centre = r.estimate->centre_B.head<2>();
      near.half = Eigen::Vector2d::Constant(detector_->model().box.length);
      const auto t0 = std::chrono::steady_clock::now();
      look->prepared = Prepare(shot);
      const detector::fusion::ImageRegion roi = RegionRoi(near, floor_z_, shot.frame.intrinsics, shot.X_BC_reported);
      auto judged = options_.ordered_sensors ? detector_->Choose(*look->prepared, roi) : detector_->Judge(*look->prepared, roi);
      const auto seen =
          judged.candidate ? detector_->Locate(*look->prepared, look->prepared->candidates[*judged.candidate]) : std::nullopt;
      if (seen) {
        seen_on_approach.insert(seen_on_approach.end(), seen->views.begin(), seen->views.end());
        r.estimate = detector_->Refit(estimate, seen_on_approach);
      }
      views.push_back({std::move(*look->prepared), std::move(judged)});
      detection_s_ += sim::SecondsSince(t0);
    } catch (const sim::InjectedFault&) {
      continue;  // a failed refinement view leaves the estimate and the evidence as they were
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  detector::fusion::Settled settled = detector::fusion::Settled::kOpen;
  const detector::fusion::Settle verdict = options_.ordered_sensors ? settle : detector::fusion::Settle{};
  r.evidence = detector_->Complete(views, verdict, &settled);
  settled_early_ += settled != detector::fusion::Settled::kOpen;
  detection_s_ += sim::SecondsSince(t0);
  return r;
}

RegionVerdict ArmRegionAnalyzer::AskJudge(const Shot& shot, const Region& region) {
  const auto t0 = std::chrono::steady_clock::now();
  sim::SensorFrame seen = shot.frame;  // the images shared; the pose the arm reports, not the true one
  seen.X_BC = shot.X_BC_reported;
  const RegionVerdict v = judge_->Judge(seen, region);
  const auto& e = v.evidence;
  SEEKSIM_THROW_UNLESS(std::isfinite(e.given_present) && std::isfinite(e.given_absent) && e.given_present >= 0 && e.given_absent >= 0,
                       "detector '" << judge_->name() << "': likelihoods must be finite and >= 0, not " << e.given_present << " and "
                                    << e.given_absent);
  SEEKSIM_THROW_UNLESS(!v.location || v.location->centre_B.allFinite(),
                       "detector '" << judge_->name() << "': the location must be finite");
  detection_s_ += sim::SecondsSince(t0);
  return v;
}

}  // namespace seeksim::scenarios
