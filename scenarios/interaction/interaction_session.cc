#include "scenarios/interaction/interaction_session.h"

#include "scenarios/experiments/derived_seed.h"

#include <iomanip>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <random>
#include <sstream>

#include "detector/graph/pointing_tracker.h"
#include "scenarios/experiments/build_info.h"
#include "scenarios/setup/hand_rig.h"
#include "scenarios/setup/hand_trajectory.h"
#include "scenarios/interaction/interaction_view.h"
#include "scenarios/interaction/interaction_world.h"
#include "scenarios/experiments/scene_catalog.h"
#include "scenarios/experiments/statistics.h"
#include "sim/arm.h"
#include "sim/check.h"
#include "sim/frame_io.h"
#include "sim/renderer.h"
#include "sim/sensor_noise.h"
#include "sim/video_file.h"
#include "sim/write_queue.h"

namespace seeksim::scenarios {
namespace graph = detector::graph;

namespace {

DirectionErrors Summarize(const std::vector<double>& errors_deg) {
  DirectionErrors e;
  e.frames = static_cast<int>(errors_deg.size());
  if (!errors_deg.empty()) e.median_deg = Median(errors_deg), e.p95_deg = Quantile(errors_deg, 0.95);
  return e;
}

using Clock = std::chrono::steady_clock;
double MsSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

planner::PointingRay TruthRay(const HandRig& rig) {
  const PointingTruth t = rig.Truth();
  return planner::PointingRay::Make(t.fingertip_B, t.direction_B);
}

// Logs each transition the machine made since `seen`.
void LogTransitions(const planner::InteractionStateMachine& fsm, size_t& seen, std::ostream& log) {
  for (; seen < fsm.transitions().size(); ++seen) {
    const planner::InteractionTransition& t = fsm.transitions()[seen];
    char line[200];
    std::snprintf(line, sizeof line, "  t = %6.3f s  state %d -> %d (%s)%s%s\n", t.time_s, static_cast<int>(t.from),
                  static_cast<int>(t.to), StateName(t.to).c_str(), t.object.empty() ? "" : ", object ",
                  t.object.c_str());
    log << line;
    if (t.to == planner::InteractionState::kDone) log << "  command " << *fsm.command() << " (area " << t.area << ")\n";
  }
}

// One closed-loop session: set-up and the world model, the scripted command, then frame after frame
// (physics, the jittered hand, render, sensor, tracker, state machine, feedback), then the result.
class Session {
 public:
  Session(const InteractionScenario& s, const InteractionRunOptions& o, std::ostream& log)
      : s_(s), o_(o), log_(log), scene_(ResolveScene(s.scene)), world_(Load(s, scene_)),
        arm_(world_, scene_.arm_joints, scene_.robot_camera), rig_(world_), renderer_(world_),
        tracker_(graph::TargetDetector::Load("pointing_hand")), rng_(s.seed),
        camera_(world_.camera_id(scene_.robot_camera)), noise_(sim::SensorNoiseOptions::FromName(s.noise)) {
    r_.scenario = s.name;
    r_.file = s.file;
    r_.seed = s.seed;
    r_.width = o.width > 0 ? o.width : s.width;
    r_.height = o.height > 0 ? o.height : s.height;
    r_.scenario_expects = s.expected_command;
    r_.world_model = s.world_model;
    frames_ = static_cast<int>(std::floor(s.duration_s * s.frame_rate_hz + 1e-9)) + 1;
    render_.width = r_.width;
    render_.height = r_.height;
    render_.labels = false;
  }

  InteractionResult Run() {
    // The robot looks where the scenario says (physics moves the arm there).
    if (s_.camera_eye_B) LookFrom(arm_, *s_.camera_eye_B, *s_.camera_look_at_B, s_.file + ": camera");
    const planner::WorldModel truth_world = WorldModelFromTruth(world_, s_);
    const HandTrajectory trajectory = HandTrajectory::FromYaml(
        s_.keyframes, s_.file + ": hand.keyframes", rig_,
        [&](const std::string& name) { return truth_world.objects[truth_world.IndexOf(name)].centre_B; });
    const planner::WorldModel world_model = PerceivedWorld(truth_world);
    ScriptedCommand(truth_world, trajectory);
    log_ << s_.name << ": " << frames_ << " frames at " << s_.frame_rate_hz << " Hz, " << r_.width << "x" << r_.height
         << ", noise " << s_.noise << ", seed " << s_.seed << ", world model " << r_.world_model << "\n";
    if (r_.expected_command) log_ << "  the script implies " << *r_.expected_command << " at " << *r_.expected_time_s << " s\n";
    if (!o_.out.empty()) {
      std::filesystem::create_directories(o_.out + "/frames");
      if (o_.write_video) video_ = std::make_unique<sim::VideoFile>(o_.out + "/feedback.mp4", s_.frame_rate_hz, cv::Size(r_.width, r_.height));
    }
    planner::InteractionStateMachine fsm(world_model, s_.interaction);
    const Clock::time_point loop_start = Clock::now();
    const double t0 = world_.time();
    Loop(t0, trajectory, fsm);
    writes_.Wait();
    const double loop_ms = MsSince(loop_start);
    if (video_) video_->Finish();
    Finish(fsm, loop_ms);
    if (!o_.out.empty()) sim::WriteTextAtomically(InteractionJson(r_).dump(2) + "\n", o_.out + "/session.json");
    return r_;
  }

 private:
  static sim::World Load(const InteractionScenario& s, const SceneInfo& scene) {
    SEEKSIM_THROW_UNLESS(!scene.robot_camera.empty() && !scene.arm_joints.empty(),
                         s.file << ": field 'scene' = '" << s.scene << "' has no robot arm camera");
    return LoadScene(scene);
  }

  double FrameTime(int k) const { return k / s_.frame_rate_hz; }

  // The world model the session starts with, and each object's error against the truth.
  planner::WorldModel PerceivedWorld(const planner::WorldModel& truth_world) {
    planner::WorldModel world_model = truth_world;
    if (s_.world_model == "detection") {
      // The robot perceives the kitchen before the person comes; its own draws, from the scenario's seed.
      std::mt19937_64 perception_rng(DerivedSeed(s_.seed, 1));
      world_model = WorldModelFromDetection(world_, arm_, rig_, renderer_, s_, truth_world, perception_rng, log_);
    }
    for (const planner::WorldObject& o : world_model.objects) {
      double error = NAN;
      for (const planner::WorldObject& t : truth_world.objects) {
        if (t.name == o.name) error = (t.centre_B - o.centre_B).norm();
      }
      // The table's box is its legs too: what matters is the height of the plane the drag moves on.
      if (o.name == s_.table) error = std::abs((world_model.table_point_B - truth_world.table_point_B).dot(truth_world.table_normal_B));
      r_.world_model_errors.emplace_back(o, error);
    }
    r_.missing_objects = world_model.missing;
    return world_model;
  }

  // What the script implies: the same machine on the scripted (unjittered) ground-truth ray.
  void ScriptedCommand(const planner::WorldModel& truth_world, const HandTrajectory& trajectory) {
    planner::InteractionStateMachine oracle(truth_world, s_.interaction);
    for (int k = 0; k < frames_; ++k) {
      rig_.Apply(trajectory.At(FrameTime(k)));
      oracle.Update(FrameTime(k), TruthRay(rig_));
    }
    r_.expected_command = oracle.command();
    r_.expected_time_s = oracle.command_time_s();
  }

  // Physics (the robot holding its view) up to frame k's time, then the scripted hand with its jitter.
  void MoveTheWorld(int k, double t0, const HandTrajectory& trajectory) {
    const double t = FrameTime(k);
    const int steps = static_cast<int>(std::lround((t0 + t - world_.time()) / world_.timestep()));
    if (steps > 0) world_.Step(steps);
    HandPose pose = trajectory.At(t);
    const double jitter_angle = s_.jitter_angle_deg * M_PI / 180;
    for (int a = 0; a < 3; ++a) pose.wrist_B[a] += s_.jitter_position_m * unit_(rng_);
    pose.heading += jitter_angle * unit_(rng_);
    pose.tilt += jitter_angle * unit_(rng_);
    pose.roll += jitter_angle * unit_(rng_);
    rig_.Apply(pose);
  }

  // What the simulation gives the robot at frame k: the sensor's frame, and the truth for scoring.
  struct Sensed {
    int k = 0;
    sim::RgbdFrame frame;
    PointingTruth truth;
    int hand_pixels = 0;
  };

  // The frames, each sensed (on this thread, which holds the GL context) while the one before is
  // detected (on another): nothing the detection yields moves the world, so the results are the
  // serial run's (InteractionRunOptions::pipelined).
  void Loop(double t0, const HandTrajectory& trajectory, planner::InteractionStateMachine& fsm) {
    std::future<void> detecting;
    for (int k = 0; k < frames_; ++k) {
      auto sensed = std::make_shared<Sensed>(Sense(k, t0, trajectory));
      if (!o_.pipelined) {
        Respond(*sensed, fsm);
        continue;
      }
      if (detecting.valid()) detecting.get();
      detecting = std::async(std::launch::async, [this, sensed, &fsm] { Respond(*sensed, fsm); });
    }
    if (detecting.valid()) detecting.get();
  }

  Sensed Sense(int k, double t0, const HandTrajectory& trajectory) {
    Sensed out;
    out.k = k;
    MoveTheWorld(k, t0, trajectory);
    out.truth = rig_.Truth();
    const Clock::time_point start = Clock::now();
    out.frame = renderer_.Render(world_, camera_, render_);
    render_ms_.push_back(MsSince(start));
    out.hand_pixels = rig_.VisibleHandPixels(renderer_, camera_, out.frame);  // scoring only
    std::mt19937_64 noise_rng(rng_());
    sim::ApplySensorNoise(noise_, noise_rng, out.frame);
    return out;
  }

  // The robot's side of frame k: tracker, state machine, scoring, feedback.
  void Respond(const Sensed& sensed, planner::InteractionStateMachine& fsm) {
    const double t = FrameTime(sensed.k);
    Clock::time_point start = Clock::now();
    const graph::TrackedPointing tracked = tracker_.Update(sensed.frame);
    std::optional<planner::PointingRay> ray;
    if (tracked.detection) ray = planner::PointingRay::Make(tracked.detection->fingertip_B, tracked.detection->direction_B);
    detect_ms_.push_back(MsSince(start));
    start = Clock::now();
    fsm.Update(t, ray);
    interact_ms_.push_back(MsSince(start));
    LogTransitions(fsm, logged_, log_);
    Record(t, tracked, ray, sensed.truth, sensed.hand_pixels, fsm);
    if (!o_.out.empty() && (o_.write_frames || video_)) WriteFeedback(sensed.k, DrawFeedback(sensed.frame, fsm, ray, t));
  }

  // Scoring only: the frame's detection against the hand's truth.
  void Record(double t, const graph::TrackedPointing& tracked, const std::optional<planner::PointingRay>& ray,
              const PointingTruth& truth, int hand_pixels, const planner::InteractionStateMachine& fsm) {
    InteractionFrame f;
    f.time_s = t;
    f.detected = ray.has_value();
    f.hand_pixels = hand_pixels;
    if (hand_pixels >= kVisibleHandPixels * static_cast<double>(r_.width) * r_.height / (640.0 * 480.0)) {
      ++r_.visible_frames;
      r_.detected_in_visible += f.detected;
    }
    f.tracking = tracked.tracking;
    f.state = static_cast<int>(fsm.state());
    if (fsm.pointed()) f.pointed = fsm.world().objects[*fsm.pointed()].name;
    if (ray) {
      f.fingertip_error_m = (ray->origin_B - truth.fingertip_B).norm();
      f.direction_error_deg = std::acos(std::clamp(ray->direction_B.dot(truth.direction_B), -1.0, 1.0)) * 180 / M_PI;
      tip_errors_.push_back(f.fingertip_error_m);
      ++r_.detected_frames;
    }
    r_.frames.push_back(f);
  }

  // PNG and MP4 encoding run on the write queue, in frame order, while the loop goes on.
  void WriteFeedback(int k, const cv::Mat& view) {
    writes_.Push([this, k, view] {
      if (o_.write_frames) {
        char name[64];
        std::snprintf(name, sizeof name, "/frames/frame_%04d.png", k);
        sim::WriteImageAtomically(view, o_.out + name);
      }
      if (video_) video_->Write(view);
    });
  }

  void Finish(const planner::InteractionStateMachine& fsm, double loop_ms) {
    r_.command = fsm.command();
    r_.command_time_s = fsm.command_time_s();
    r_.states = fsm.visited_states();
    r_.transitions = fsm.transitions();
    r_.world = fsm.world();
    r_.render_ms = Median(render_ms_);
    r_.detect_ms = Median(detect_ms_);
    r_.interact_ms = Median(interact_ms_);
    r_.fps = 1000.0 / std::max(r_.detect_ms + r_.interact_ms, 1e-6);
    r_.render_fps = 1000.0 / std::max(r_.render_ms, 1e-6);
    r_.loop_fps = 1000.0 * frames_ / std::max(loop_ms, 1e-6);
    if (!tip_errors_.empty()) r_.median_fingertip_error_m = Median(tip_errors_);
    std::vector<double> all;
    std::map<int, std::vector<double>> by_state;
    for (const InteractionFrame& f : r_.frames) {
      if (std::isfinite(f.direction_error_deg)) all.push_back(f.direction_error_deg), by_state[f.state].push_back(f.direction_error_deg);
    }
    r_.direction_errors = Summarize(all);
    for (const auto& [state, errors] : by_state) r_.direction_errors_by_state[state] = Summarize(errors);
    if (s_.expected_command.empty()) {
      r_.passed = !r_.command;
    } else {
      r_.passed = r_.command && *r_.command == s_.expected_command && r_.expected_time_s && r_.command_time_s &&
                  std::abs(*r_.command_time_s - *r_.expected_time_s) <= 0.2;
    }
  }

  const InteractionScenario& s_;
  const InteractionRunOptions& o_;
  std::ostream& log_;
  const SceneInfo scene_;
  sim::World world_;
  sim::Arm arm_;
  HandRig rig_;
  sim::Renderer renderer_;
  graph::PointingTracker tracker_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
  const int camera_;                    // the robot camera's id
  const sim::SensorNoiseOptions noise_;
  sim::RenderOptions render_;           // the session's size, no labels
  int frames_ = 0;
  InteractionResult r_;
  std::unique_ptr<sim::VideoFile> video_;
  sim::WriteQueue writes_;              // declared after video_: it finishes its jobs before video_ goes
  std::vector<double> render_ms_, detect_ms_, interact_ms_, tip_errors_;
  size_t logged_ = 0;
};

}  // namespace

InteractionResult RunInteraction(const InteractionScenario& s, const InteractionRunOptions& o, std::ostream& log) {
  return Session(s, o, log).Run();
}

}  // namespace seeksim::scenarios
