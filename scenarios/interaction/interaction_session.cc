#include "scenarios/interaction/interaction_session.h"

#include "scenarios/experiments/derived_seed.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <opencv2/videoio.hpp>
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

namespace seeksim::scenarios {
namespace graph = detector::graph;

namespace {

using Clock = std::chrono::steady_clock;
double MsSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// A number, or null where there is none (NaN: not measured).
nlohmann::json NumberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json ObjectJson(const planner::WorldObject& o) {
  return {{"name", o.name}, {"centre_B", sim::VectorJson(o.centre_B)}, {"size", sim::VectorJson(o.size)},
          {"movable", o.movable}, {"source", o.source}};
}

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

// Writes the feedback video to a temporary name and renames it when complete.
class VideoOut {
 public:
  VideoOut(const std::string& path, double fps, cv::Size size) : path_(path), partial_(path + ".partial.mp4") {
    writer_.open(partial_, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, size);
    SEEKSIM_THROW_UNLESS(writer_.isOpened(), "interaction: cannot write the video " << partial_ << " (OpenCV's FFMPEG back-end)");
  }
  ~VideoOut() {
    if (writer_.isOpened()) {
      writer_.release();
      std::filesystem::remove(partial_);  // incomplete: never left behind
    }
  }
  void Write(const cv::Mat& bgr) { writer_.write(bgr); }
  void Finish() {
    writer_.release();
    std::filesystem::rename(partial_, path_);
  }

 private:
  std::string path_, partial_;
  cv::VideoWriter writer_;
};

}  // namespace

InteractionResult RunInteraction(const InteractionScenario& s, const InteractionRunOptions& o, std::ostream& log) {
  const SceneInfo scene = ResolveScene(s.scene);
  SEEKSIM_THROW_UNLESS(!scene.robot_camera.empty() && !scene.arm_joints.empty(),
                       s.file << ": field 'scene' = '" << s.scene << "' has no robot arm camera");
  sim::World world = LoadScene(scene);
  sim::Arm arm(world, scene.arm_joints, scene.robot_camera);
  HandRig rig(world);
  sim::Renderer renderer(world);
  graph::PointingTracker tracker(graph::TargetDetector::Load("pointing_hand"));

  InteractionResult r;
  r.scenario = s.name;
  r.file = s.file;
  r.seed = s.seed;
  r.width = o.width > 0 ? o.width : s.width;
  r.height = o.height > 0 ? o.height : s.height;
  r.scenario_expects = s.expected_command;

  // The robot looks where the scenario says (physics moves the arm there).
  if (s.camera_eye_B) LookFrom(arm, *s.camera_eye_B, *s.camera_look_at_B, s.file + ": camera");

  const planner::WorldModel truth_world = WorldModelFromTruth(world, s);
  const HandTrajectory trajectory = HandTrajectory::FromYaml(
      s.keyframes, s.file + ": hand.keyframes", rig,
      [&](const std::string& name) { return truth_world.objects[truth_world.IndexOf(name)].centre_B; });
  planner::WorldModel world_model = truth_world;
  r.world_model = s.world_model;
  if (s.world_model == "detection") {
    // The robot perceives the kitchen before the person comes; its own draws, from the scenario's seed.
    std::mt19937_64 perception_rng(DerivedSeed(s.seed, 1));
    world_model = WorldModelFromDetection(world, arm, rig, renderer, s, truth_world, perception_rng, log);
  }
  for (const planner::WorldObject& o : world_model.objects) {
    double error = NAN;
    for (const planner::WorldObject& t : truth_world.objects) {
      if (t.name == o.name) error = (t.centre_B - o.centre_B).norm();
    }
    // The table's box is its legs too: what matters is the height of the plane the drag moves on.
    if (o.name == s.table) error = std::abs((world_model.table_point_B - truth_world.table_point_B).dot(truth_world.table_normal_B));
    r.world_model_errors.emplace_back(o, error);
  }
  sim::RenderOptions render;
  render.width = r.width;
  render.height = r.height;
  render.labels = false;
  const int camera = world.camera_id(scene.robot_camera);
  const int frames = static_cast<int>(std::floor(s.duration_s * s.frame_rate_hz + 1e-9)) + 1;
  const auto frame_time = [&](int k) { return k / s.frame_rate_hz; };

  // What the script implies: the same machine on the scripted (unjittered) ground-truth ray.
  planner::InteractionStateMachine oracle(truth_world, s.interaction);
  for (int k = 0; k < frames; ++k) {
    rig.Apply(trajectory.At(frame_time(k)));
    oracle.Update(frame_time(k), TruthRay(rig));
  }
  r.expected_command = oracle.command();
  r.expected_time_s = oracle.command_time_s();

  log << s.name << ": " << frames << " frames at " << s.frame_rate_hz << " Hz, " << r.width << "x" << r.height << ", noise "
      << s.noise << ", seed " << s.seed << ", world model " << r.world_model << "\n";
  if (r.expected_command) log << "  the script implies " << *r.expected_command << " at " << *r.expected_time_s << " s\n";

  std::unique_ptr<VideoOut> video;
  if (!o.out.empty()) {
    std::filesystem::create_directories(o.out + "/frames");
    if (o.write_video) video = std::make_unique<VideoOut>(o.out + "/feedback.mp4", s.frame_rate_hz, cv::Size(r.width, r.height));
  }

  planner::InteractionStateMachine fsm(world_model, s.interaction);
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const sim::SensorNoiseOptions noise = sim::SensorNoiseOptions::FromName(s.noise);
  const double t0 = world.time();
  std::vector<double> render_ms, detect_ms, interact_ms, tip_errors, angle_errors;
  size_t logged = 0;
  const Clock::time_point loop_start = Clock::now();
  for (int k = 0; k < frames; ++k) {
    const double t = frame_time(k);
    // Physics (the robot holding its view) up to the frame's time, then the scripted hand.
    const int steps = static_cast<int>(std::lround((t0 + t - world.time()) / world.timestep()));
    if (steps > 0) world.Step(steps);
    HandPose pose = trajectory.At(t);
    const double jitter_angle = s.jitter_angle_deg * M_PI / 180;
    for (int a = 0; a < 3; ++a) pose.wrist_B[a] += s.jitter_position_m * unit(rng);
    pose.heading += jitter_angle * unit(rng);
    pose.tilt += jitter_angle * unit(rng);
    pose.roll += jitter_angle * unit(rng);
    rig.Apply(pose);
    const PointingTruth truth = rig.Truth();

    Clock::time_point start = Clock::now();
    sim::RgbdFrame frame = renderer.Render(world, camera, render);
    render_ms.push_back(MsSince(start));
    std::mt19937_64 noise_rng(rng());
    sim::ApplySensorNoise(noise, noise_rng, frame);

    start = Clock::now();
    const graph::TrackedPointing tracked = tracker.Update(frame);
    std::optional<planner::PointingRay> ray;
    if (tracked.detection) ray = planner::PointingRay::Make(tracked.detection->fingertip_B, tracked.detection->direction_B);
    detect_ms.push_back(MsSince(start));

    start = Clock::now();
    fsm.Update(t, ray);
    interact_ms.push_back(MsSince(start));
    LogTransitions(fsm, logged, log);

    InteractionFrame f;
    f.time_s = t;
    f.detected = ray.has_value();
    f.tracking = tracked.tracking;
    f.state = static_cast<int>(fsm.state());
    if (fsm.pointed()) f.pointed = fsm.world().objects[*fsm.pointed()].name;
    if (ray) {
      f.fingertip_error_m = (ray->origin_B - truth.fingertip_B).norm();
      f.direction_error_deg = std::acos(std::clamp(ray->direction_B.dot(truth.direction_B), -1.0, 1.0)) * 180 / M_PI;
      tip_errors.push_back(f.fingertip_error_m);
      angle_errors.push_back(f.direction_error_deg);
      ++r.detected_frames;
    }
    r.frames.push_back(f);

    if (!o.out.empty() && (o.write_frames || video)) {
      const cv::Mat view = DrawFeedback(frame, fsm, ray, t);
      if (o.write_frames) {
        char name[64];
        std::snprintf(name, sizeof name, "/frames/frame_%04d.png", k);
        sim::WriteImageAtomically(view, o.out + name);
      }
      if (video) video->Write(view);
    }
  }
  const double loop_ms = MsSince(loop_start);
  if (video) video->Finish();

  r.command = fsm.command();
  r.command_time_s = fsm.command_time_s();
  r.states = fsm.visited_states();
  r.transitions = fsm.transitions();
  r.world = fsm.world();
  r.render_ms = Median(render_ms);
  r.detect_ms = Median(detect_ms);
  r.interact_ms = Median(interact_ms);
  r.fps = 1000.0 / std::max(r.detect_ms + r.interact_ms, 1e-6);
  r.render_fps = 1000.0 / std::max(r.render_ms, 1e-6);
  r.loop_fps = 1000.0 * frames / std::max(loop_ms, 1e-6);
  if (!tip_errors.empty()) {
    r.median_fingertip_error_m = Median(tip_errors);
    r.median_direction_error_deg = Median(angle_errors);
  }
  if (s.expected_command.empty()) {
    r.passed = !r.command;
  } else {
    r.passed = r.command && *r.command == s.expected_command && r.expected_time_s && r.command_time_s &&
               std::abs(*r.command_time_s - *r.expected_time_s) <= 0.2;
  }
  if (!o.out.empty()) sim::WriteTextAtomically(InteractionJson(r).dump(2) + "\n", o.out + "/session.json");
  return r;
}

std::string FormatInteraction(const InteractionResult& r) {
  std::ostringstream os;
  char line[256];
  os << "interaction " << r.scenario << " (" << r.width << "x" << r.height << ", seed " << r.seed << ", world model "
     << r.world_model << ")\n";
  std::snprintf(line, sizeof line, "%-10s %-26s %s\n", "time (s)", "transition", "object / area");
  os << line;
  for (const planner::InteractionTransition& t : r.transitions) {
    const std::string what = std::to_string(static_cast<int>(t.from)) + " -> " + std::to_string(static_cast<int>(t.to)) + " (" +
                             StateName(t.to) + ")";
    std::snprintf(line, sizeof line, "%10.3f %-26s %s%s%s\n", t.time_s, what.c_str(), t.object.c_str(),
                  t.area.empty() ? "" : " in ", t.area.c_str());
    os << line;
  }
  if (r.world_model != "ground_truth") {
    std::snprintf(line, sizeof line, "%-12s %-13s %-24s %-20s %s\n", "world model", "source", "centre (base, m)", "size (m)",
                  "error (mm)");
    os << line;
    for (const auto& [o, error] : r.world_model_errors) {
      std::snprintf(line, sizeof line, "%-12s %-13s (%6.3f %6.3f %6.3f) (%5.3f %5.3f %5.3f) %8.1f\n", o.name.c_str(), o.source.c_str(),
                    o.centre_B.x(), o.centre_B.y(), o.centre_B.z(), o.size.x(), o.size.y(), o.size.z(), 1000 * error);
      os << line;
    }
  }
  std::string states;
  for (int v : r.states) states += (states.empty() ? "" : ", ") + std::to_string(v);
  os << "states visited: " << states << "\n";
  os << "command:        " << (r.command ? *r.command : "none");
  if (r.command_time_s) {
    std::snprintf(line, sizeof line, " at %.3f s", *r.command_time_s);
    os << line;
  }
  os << "\nscript implies: " << (r.expected_command ? *r.expected_command : "none");
  if (r.expected_time_s) {
    std::snprintf(line, sizeof line, " at %.3f s", *r.expected_time_s);
    os << line;
    if (r.command_time_s) {
      std::snprintf(line, sizeof line, " (session %+.3f s)", *r.command_time_s - *r.expected_time_s);
      os << line;
    }
  }
  os << "\nscenario expects: " << (r.scenario_expects.empty() ? "no command" : r.scenario_expects) << " -> "
     << (r.passed ? "PASS" : "FAIL") << "\n";
  std::snprintf(line, sizeof line,
                "hand detected in %d of %zu frames; median fingertip error %.1f mm, direction error %.2f deg\n",
                r.detected_frames, r.frames.size(), 1000 * r.median_fingertip_error_m, r.median_direction_error_deg);
  os << line;
  std::snprintf(line, sizeof line,
                "rates (wall clock, medians): detection + interaction %.1f ms = %.1f fps; bare render %.1f ms = %.1f fps; "
                "whole loop %.1f fps\n",
                r.detect_ms + r.interact_ms, r.fps, r.render_ms, r.render_fps, r.loop_fps);
  os << line;
  return os.str();
}

nlohmann::json InteractionJson(const InteractionResult& r) {
  nlohmann::json transitions = nlohmann::json::array();
  for (const planner::InteractionTransition& t : r.transitions) {
    transitions.push_back({{"time_s", t.time_s}, {"from", static_cast<int>(t.from)}, {"to", static_cast<int>(t.to)},
                           {"object", t.object}, {"area", t.area}});
  }
  nlohmann::json frames = nlohmann::json::array();
  for (const InteractionFrame& f : r.frames) {
    frames.push_back({{"time_s", f.time_s}, {"detected", f.detected}, {"tracking", f.tracking}, {"state", f.state}, {"pointed", f.pointed},
                      {"fingertip_error_m", NumberOrNull(f.fingertip_error_m)},
                      {"direction_error_deg", NumberOrNull(f.direction_error_deg)}});
  }
  nlohmann::json objects = nlohmann::json::array();
  for (const planner::WorldObject& o : r.world.objects) objects.push_back(ObjectJson(o));
  nlohmann::json perceived = nlohmann::json::array();
  for (const auto& [o, error] : r.world_model_errors) {
    nlohmann::json j = ObjectJson(o);
    j["error_m"] = NumberOrNull(error);
    perceived.push_back(j);
  }
  const auto optional_number = [](const std::optional<double>& v) { return v ? NumberOrNull(*v) : nlohmann::json(nullptr); };
  const auto optional_text = [](const std::optional<std::string>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  return {{"schema_version", 1},
          {"scenario", r.scenario},
          {"file", r.file},
          {"seed", r.seed},
          {"git_revision", kGitRevision},
          {"width", r.width},
          {"height", r.height},
          {"world_model", r.world_model},
          {"command", optional_text(r.command)},
          {"command_time_s", optional_number(r.command_time_s)},
          {"expected_command", optional_text(r.expected_command)},
          {"expected_time_s", optional_number(r.expected_time_s)},
          {"scenario_expects", r.scenario_expects},
          {"passed", r.passed},
          {"states", r.states},
          {"transitions", transitions},
          {"fps", r.fps},
          {"render_fps", r.render_fps},
          {"loop_fps", r.loop_fps},
          {"detect_ms", r.detect_ms},
          {"interact_ms", r.interact_ms},
          {"render_ms", r.render_ms},
          {"detected_frames", r.detected_frames},
          {"median_fingertip_error_m", NumberOrNull(r.median_fingertip_error_m)},
          {"median_direction_error_deg", NumberOrNull(r.median_direction_error_deg)},
          {"frames", frames},
          {"world_model_objects", perceived},
          {"world_objects", objects}};
}

}  // namespace seeksim::scenarios
