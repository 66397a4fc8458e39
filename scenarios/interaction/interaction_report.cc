// The report half of interaction_session.h: a session's result as a readable table and as
// session.json.
#include "scenarios/interaction/interaction_session.h"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "scenarios/experiments/build_info.h"
#include "scenarios/interaction/interaction_view.h"
#include "sim/frame_io.h"

namespace seeksim::scenarios {
namespace {

// A number, or null where there is none (NaN: not measured).
nlohmann::json NumberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json ObjectJson(const planner::WorldObject& o) {
  return {{"name", o.name}, {"centre_B", sim::VectorJson(o.centre_B)}, {"size", sim::VectorJson(o.size)},
          {"movable", o.movable}, {"source", o.source}};
}

// The state machine's states by number (seed 000 VII.B's five).
const char* StateName(int state) {
  static const char* names[] = {"", "waiting", "selected", "confirmed", "moving", "done"};
  return state >= 1 && state <= 5 ? names[state] : "?";
}

}  // namespace

std::string FormatDirectionErrors(const InteractionResult& r) {
  std::ostringstream os;
  char line[160];
  std::snprintf(line, sizeof line, "direction error over %d frames with the hand: %.2f deg median, %.2f deg p95\n",
                r.direction_errors.frames, r.direction_errors.median_deg, r.direction_errors.p95_deg);
  os << line;
  for (const auto& [state, e] : r.direction_errors_by_state) {
    std::snprintf(line, sizeof line, "  state %d (%s): %d frames, %.2f deg median, %.2f deg p95\n", state, StateName(state), e.frames,
                  e.median_deg, e.p95_deg);
    os << line;
  }
  return os.str();
}

nlohmann::json DirectionErrorsJson(const InteractionResult& r) {
  nlohmann::json by_state = nlohmann::json::object();
  for (const auto& [state, e] : r.direction_errors_by_state) {
    by_state[std::to_string(state)] = {{"state", StateName(state)},
                                       {"frames", e.frames},
                                       {"direction_error_deg_median", NumberOrNull(e.median_deg)},
                                       {"direction_error_deg_p95", NumberOrNull(e.p95_deg)}};
  }
  return {{"direction_error_deg_median", NumberOrNull(r.direction_errors.median_deg)},
          {"direction_error_deg_p95", NumberOrNull(r.direction_errors.p95_deg)},
          {"by_state", by_state}};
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
    for (const std::string& name : r.missing_objects) os << std::left << std::setw(13) << name << std::right << "missing\n";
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
                "hand detected in %d of %zu frames; median fingertip error %.1f mm\n", r.detected_frames, r.frames.size(),
                1000 * r.median_fingertip_error_m);
  os << line << FormatDirectionErrors(r);
  std::snprintf(line, sizeof line, "hand in view (palm and finger >= %d pixels at 640x480) in %d frames, detected in %d of them (%.1f%%)\n",
                kVisibleHandPixels, r.visible_frames, r.detected_in_visible,
                r.visible_frames ? 100.0 * r.detected_in_visible / r.visible_frames : 0.0);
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
    frames.push_back({{"time_s", f.time_s}, {"detected", f.detected}, {"hand_pixels", f.hand_pixels}, {"tracking", f.tracking},
                      {"state", f.state}, {"pointed", f.pointed},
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
  nlohmann::json j = {{"schema_version", 1},
          {"scenario", r.scenario},
          {"file", r.file},
          {"seed", r.seed},
          {"git_revision", kGitRevision},
          {"width", r.width},
          {"height", r.height},
          {"world_model", r.world_model},
          {"missing_objects", r.missing_objects},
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
          {"visible_frames", r.visible_frames},
          {"detected_in_visible", r.detected_in_visible},
          {"median_fingertip_error_m", NumberOrNull(r.median_fingertip_error_m)},
          {"frames", frames},
          {"world_model_objects", perceived},
          {"world_objects", objects}};
  j.update(DirectionErrorsJson(r));
  return j;
}

}  // namespace seeksim::scenarios
