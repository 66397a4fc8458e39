#include "scenarios/trials/green_box_trial_json.h"

#include "sim/check.h"
#include "sim/frame_io.h"

namespace seeksim::scenarios {

nlohmann::json TrialJson(const GreenBoxTrial& t) {
  nlohmann::json j;
  j["index"] = t.index;
  j["present"] = t.present;
  if (t.present) j["truth"] = {{"x", t.truth.x()}, {"y", t.truth.y()}, {"yaw", t.truth.z()}};
  j["luminosity"] = t.luminosity;
  nlohmann::json layout = {{"clutter", t.layout.clutter}, {"box_colour", sim::VectorJson(t.layout.colour)}};
  layout["lookalikes"] = nlohmann::json::array();
  for (const PlacedLookalike& a : t.layout.lookalikes) {
    layout["lookalikes"].push_back({{"kind", a.kind}, {"x", a.at.x()}, {"y", a.at.y()}, {"yaw", a.at.z()}});
  }
  if (t.layout.occluder) layout["occluder"] = sim::VectorJson(*t.layout.occluder);
  if (!t.layout.floor.empty()) layout["floor"] = t.layout.floor;
  if (t.layout.box_specular >= 0) layout["box_specular"] = t.layout.box_specular;
  if (!t.layout.lights.empty()) {
    layout["lights"] = nlohmann::json::array();
    for (const LightSetting& l : t.layout.lights) {
      layout["lights"].push_back({{"name", l.name}, {"active", l.active}, {"dir", sim::VectorJson(l.dir)}, {"colour", sim::VectorJson(l.colour)}});
    }
  }
  j["layout"] = layout;
  if (!t.error.empty()) j["error"] = t.error;
  j["status"] = t.error.empty() ? planner::SearchStatusName(t.result.status) : "error";
  j["message"] = t.result.message;
  j["probability"] = t.result.probability;
  j["snapshots"] = t.result.snapshots;
  j["lost_views"] = t.result.lost_views;
  j["refine_snapshots"] = t.result.refine_snapshots;
  j["rejected_on_approach"] = t.result.rejected_on_approach;
  j["sim_time_s"] = t.result.time_s;
  j["travel_m"] = t.result.travel_m;
  j["success"] = t.success;
  j["wall_s"] = t.wall_s;
  j["detection_s"] = t.detection_s;
  j["settled_early"] = t.settled_early;
  if (t.result.location) {
    const auto& l = *t.result.location;
    j["estimate"] = {{"x", l.centre_B.x()}, {"y", l.centre_B.y()}, {"z", l.centre_B.z()}, {"yaw", l.yaw},
                     {"from_depth", l.from_depth}, {"triangle_distance_m", l.triangle_distance}};
    nlohmann::json corners = nlohmann::json::array();
    for (const auto& c : l.corners_B) corners.push_back(sim::VectorJson(c));
    j["estimate"]["corners_B"] = corners;
    if (t.present) j["error_mm"] = t.error_mm;
  }
  j["steps"] = nlohmann::json::array();
  for (const planner::SearchStep& s : t.result.steps) {
    j["steps"].push_back({{"x", s.region.centre.x()}, {"y", s.region.centre.y()}, {"half", {s.region.half.x(), s.region.half.y()}},
                          {"depth", s.region.depth}, {"outcome", planner::RegionOutcomeName(s.outcome)},
                          {"probability", s.probability}, {"message", s.message}});
    if (s.scores) {
      j["steps"].back()["scores"] = {{"colour", s.scores->colour}, {"shape", s.scores->shape}, {"texture", s.scores->texture},
                                         {"visible", s.scores->visible}, {"shape_read", s.scores->shape_read},
                                         {"texture_read", s.scores->texture_read}};
    }
  }
  return j;
}

GreenBoxTrial TrialFromJson(const nlohmann::json& j, const std::string& source) {
  try {
    GreenBoxTrial t;
    t.index = j.at("index");
    t.present = j.at("present");
    if (t.present) t.truth = Eigen::Vector3d(j.at("truth").at("x"), j.at("truth").at("y"), j.at("truth").at("yaw"));
    t.luminosity = j.value("luminosity", 1.0);
    t.layout.present = t.present;
    t.layout.box = t.truth;
    if (j.contains("layout")) {
      const nlohmann::json& l = j["layout"];
      t.layout.clutter = l.value("clutter", true);
      if (l.contains("box_colour")) t.layout.colour = Eigen::Vector3d(l["box_colour"][0], l["box_colour"][1], l["box_colour"][2]);
      if (l.contains("lookalikes")) {
        for (const nlohmann::json& a : l["lookalikes"]) {
          t.layout.lookalikes.push_back({a.at("kind"), Eigen::Vector3d(a.at("x"), a.at("y"), a.at("yaw"))});
        }
      }
      if (l.contains("occluder")) t.layout.occluder = Eigen::Vector3d(l["occluder"][0], l["occluder"][1], l["occluder"][2]);
      t.layout.floor = l.value("floor", std::string());
      t.layout.box_specular = l.value("box_specular", -1.0);
      if (l.contains("lights")) {
        for (const nlohmann::json& a : l["lights"]) {
          t.layout.lights.push_back({a.at("name"), a.at("active"), Eigen::Vector3d(a.at("dir")[0], a.at("dir")[1], a.at("dir")[2]),
                                     Eigen::Vector3d(a.at("colour")[0], a.at("colour")[1], a.at("colour")[2])});
        }
      }
    }
    t.error = j.value("error", "");
    const std::string status = j.at("status");
    for (planner::SearchStatus s : {planner::SearchStatus::kFound, planner::SearchStatus::kBestFound,
                                    planner::SearchStatus::kAbsent, planner::SearchStatus::kBudgetExhausted}) {
      if (status == planner::SearchStatusName(s)) t.result.status = s;
    }
    t.result.probability = j.at("probability");
    t.result.snapshots = j.at("snapshots");
    t.result.travel_m = j.at("travel_m");
    t.success = j.at("success");
    t.error_mm = j.value("error_mm", 0.0);
    t.wall_s = j.value("wall_s", 0.0);
    t.detection_s = j.value("detection_s", 0.0);
    t.settled_early = j.value("settled_early", 0);
    if (j.contains("estimate")) {
      detector::fusion::BoxEstimate e;
      e.centre_B = Eigen::Vector3d(j["estimate"].at("x"), j["estimate"].at("y"), j["estimate"].at("z"));
      e.yaw = j["estimate"].at("yaw");
      t.result.location = e;
    }
    for (const nlohmann::json& s : j.at("steps")) {
      planner::SearchStep step;
      step.region.centre = Eigen::Vector2d(s.at("x"), s.at("y"));
      // Square regions were written as one number before the rows x cols split.
      const nlohmann::json& half = s.at("half");
      step.region.half = half.is_array() ? Eigen::Vector2d(half.at(0), half.at(1)) : Eigen::Vector2d::Constant(half.get<double>());
      step.region.depth = s.at("depth");
      step.probability = s.at("probability");
      const std::string outcome = s.at("outcome");
      for (planner::RegionOutcome o : {planner::RegionOutcome::kFound, planner::RegionOutcome::kRejected,
                                       planner::RegionOutcome::kLikely, planner::RegionOutcome::kUnknown,
                                       planner::RegionOutcome::kUnreachable}) {
        if (outcome == planner::RegionOutcomeName(o)) step.outcome = o;
      }
      t.result.steps.push_back(step);
    }
    return t;
  } catch (const nlohmann::json::exception& e) {
    SEEKSIM_THROW(source << ": not a trial of seeksim run: " << e.what());
  }
}

}  // namespace seeksim::scenarios
