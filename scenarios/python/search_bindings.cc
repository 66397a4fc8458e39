// The search a look at a time: Region (a workspace rectangle with its queue priority), the search's
// view (a dict: its open regions, the latest look, the result so far: planner/search_episode.h) and
// GreenBoxTrial (scenarios/trials/green_box_episode.h), which GreenBoxSearchEnv steps. A trial's
// ground truth reaches Python only through finish(), once the search has ended.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "planner/search_episode.h"
#include "planner/search_options.h"
#include "scenarios/python/bindings.h"
#include "scenarios/python/frame.h"
#include "scenarios/python/search.h"
#include "scenarios/trials/green_box_trial_json.h"
#include "sim/check.h"
#include "sim/option_schema_json.h"

namespace seeksim::python {
namespace {

nlohmann::json EstimateJson(const detector::fusion::BoxEstimate& l) {
  return {{"x", l.centre_B.x()}, {"y", l.centre_B.y()}, {"z", l.centre_B.z()}, {"yaw", l.yaw}, {"from_depth", l.from_depth}};
}

nlohmann::json LookJson(const planner::SearchEpisode& e) {
  const planner::RegionAnalysis* a = e.last_look();
  if (a == nullptr) return nullptr;
  nlohmann::json j = {{"captured", a->captured}, {"lost", a->lost}, {"message", a->message},
                      {"given_present", a->evidence.given_present}, {"given_absent", a->evidence.given_absent},
                      {"prior", e.last_prior()}, {"posterior", a->evidence.Posterior(e.last_prior())}};
  if (a->scores) {
    j["scores"] = {{"colour", a->scores->colour}, {"shape", a->scores->shape}, {"texture", a->scores->texture},
                   {"visible", a->scores->visible}, {"shape_read", a->scores->shape_read}, {"texture_read", a->scores->texture_read}};
  }
  if (a->location) j["estimate"] = EstimateJson(*a->location);
  return j;
}

nlohmann::json ResultJson(const planner::SearchEpisode& e) {
  const planner::SearchResult& r = e.result();
  nlohmann::json j = {{"done", e.done()},
                      {"snapshots", r.snapshots},
                      {"refine_snapshots", r.refine_snapshots},
                      {"lost_views", r.lost_views},
                      {"rejected_on_approach", r.rejected_on_approach},
                      {"sim_time_s", r.time_s},
                      {"travel_m", r.travel_m},
                      {"looks", r.steps.size()}};
  if (e.done()) {
    j["status"] = planner::SearchStatusName(r.status);
    j["message"] = r.message;
    j["probability"] = r.probability;
    if (r.location) j["estimate"] = EstimateJson(*r.location);
  }
  j["steps"] = nlohmann::json::array();
  for (const planner::SearchStep& s : r.steps) {
    j["steps"].push_back({{"x", s.region.centre.x()}, {"y", s.region.centre.y()}, {"depth", s.region.depth}, {"id", s.region.id},
                          {"outcome", planner::RegionOutcomeName(s.outcome)}, {"probability", s.probability}, {"message", s.message}});
  }
  return j;
}

}  // namespace

nlohmann::json SearchOptionsJson(const planner::SearchOptions& o) {
  nlohmann::json j = options::ToJson(planner::SearchOptionsSchema(), o);
  j["workspace"] = {{"x", o.workspace.centre.x()}, {"y", o.workspace.centre.y()}, {"side", o.workspace.side}};
  return j;
}

py::dict SearchView(const planner::SearchEpisode& e) {
  py::dict view;
  view["open"] = py::cast(e.open());
  view["last_look"] = ToPython(LookJson(e));
  view["result"] = ToPython(ResultJson(e));
  view["options"] = ToPython(SearchOptionsJson(e.options()));
  view["done"] = e.done();
  return view;
}

planner::SearchAction ActionFromPython(const py::handle& action, std::size_t open) {
  if (py::isinstance<py::str>(action)) {
    const std::string word = action.cast<std::string>();
    if (word == "found" || word == "present") return planner::SearchAction::DeclarePresent();
    if (word == "absent") return planner::SearchAction::DeclareAbsent();
    SEEKSIM_THROW("search action '" << word << "' is not one: give an open region's index, 'found' or 'absent'");
  }
  if (py::isinstance<py::bool_>(action) || !py::isinstance<py::int_>(action)) {
    SEEKSIM_THROW("search action " << std::string(py::repr(action)) << " is not one: give an open region's index (an int), 'found' or 'absent'");
  }
  const long long i = action.cast<long long>();
  SEEKSIM_THROW_UNLESS(i >= 0 && static_cast<std::size_t>(i) < open,
                       "search action " << i << ": no such open region (" << open << " are open: 0 to " << open << " - 1)");
  return planner::SearchAction::Look(static_cast<std::size_t>(i));
}

void RaiseCallbackError(const std::shared_ptr<std::optional<py::error_already_set>>& raised, const std::string& message) {
  if (raised && raised->has_value()) {
    py::error_already_set e = std::move(**raised);
    raised->reset();
    py::raise_from(e, PyExc_RuntimeError, message.c_str());
    throw py::error_already_set();
  }
  throw;
}

void BindSearch(py::module_& m) {
  py::class_<planner::Region>(m, "Region", "A rectangle of the floor workspace (base frame, metres) and its queue priority")
      .def_property_readonly("centre", [](const planner::Region& r) { return Eigen::Vector2d(r.centre); })
      .def_property_readonly("half", [](const planner::Region& r) { return Eigen::Vector2d(r.half); }, "half extents, margins included")
      .def_readonly("depth", &planner::Region::depth, "1 = the initial split")
      .def_readonly("probability", &planner::Region::probability,
                    "queue priority: an initial region's prior share, a child's posterior from its parent's image")
      .def_readonly("id", &planner::Region::id, "unique among the open regions; lower = opened earlier")
      .def_readonly("parent", &planner::Region::parent)
      .def("__repr__", [](const planner::Region& r) {
        return "<Region id " + std::to_string(r.id) + " depth " + std::to_string(r.depth) + " at (" + std::to_string(r.centre.x()) + ", " +
               std::to_string(r.centre.y()) + ") p " + std::to_string(r.probability) + ">";
      });

  py::class_<GreenBoxTrialHandle>(m, "GreenBoxTrial", "One green-box trial a look at a time (Scenario.begin_trial)")
      .def_property_readonly("index", [](const GreenBoxTrialHandle& t) { return t.index; })
      .def_property_readonly("search", [](const GreenBoxTrialHandle& t) {
        t.Check();
        return SearchView(t.episode->search());
      }, "the search now (a copy): its open regions, latest look, result so far and options")
      .def_property_readonly("done", [](const GreenBoxTrialHandle& t) {
        t.Check();
        return t.episode->done();
      })
      .def_property_readonly("error", [](const GreenBoxTrialHandle& t) {
        t.Check();
        return t.episode->error();
      })
      .def_property_readonly("frame", [](const GreenBoxTrialHandle& t) -> py::object {
        t.Check();
        const sim::SensorFrame* f = t.episode->last_frame();
        if (f == nullptr) return py::none();
        return py::cast(Frame::Sensor(*f));
      }, "the latest look's snapshot as the sensor gave it (no labels); None when it captured nothing")
      .def("act", [](GreenBoxTrialHandle& t, const py::handle& action) {
        t.Check();
        const planner::SearchAction a = ActionFromPython(action, t.episode->search().open().size());
        try {
          t.episode->Act(a);
        } catch (const std::exception& e) {
          RaiseCallbackError(t.raised, "green_box trial " + std::to_string(t.index) + ": " + e.what());
        }
      }, py::arg("action"), "an open region's index (look at it), 'found' (declare the likeliest located look) or 'absent'")
      .def("finish", [](GreenBoxTrialHandle& t) {
        t.Check();
        const scenarios::TrialOutcome outcome = t.episode->Finish();
        t.episode.reset();
        return ToPython(scenarios::TrialJson(std::any_cast<const scenarios::GreenBoxTrial&>(outcome.record)));
      }, "once done: the trial scored against ground truth, as `seeksim run --out` writes it (trial_NNNN.json)");
}

}  // namespace seeksim::python
