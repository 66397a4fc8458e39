// DetectionTrial: seed 000's detection a view at a time (scenarios/trials/detection_episode.h), which
// ActiveViewEnv steps. An action is 'home' (a view drawn near the arm's home view, as a trial's first),
// a view (an eye and the point it looks at, base frame, metres: (eye, look) or six numbers), or 'stop'.
// After a scored view that found nothing, `last["next_view"]` is where the view's scene graph points.
// A trial's ground truth reaches Python only through finish(), once it has ended.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <vector>

#include "scenarios/cli/detect_command.h"
#include "scenarios/python/bindings.h"
#include "scenarios/python/detection_trial.h"
#include "scenarios/python/frame.h"
#include "scenarios/python/search.h"
#include "sim/check.h"

namespace seeksim::python {
namespace {

nlohmann::json Vector(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json LastViewJson(const scenarios::DetectionEpisode& e) {
  nlohmann::json j = {{"result", scenarios::ViewResultName(e.last_result())}, {"views", e.views()}, {"views_left", e.views_left()}};
  if (e.views() > 0) {
    j["eye"] = Vector(e.last_eye());
    j["look"] = Vector(e.last_look());
  }
  j["detections"] = e.scored_any() ? scenarios::DetectionsJson(e.detections())["detections"] : nlohmann::json::array();
  j["next_view"] = nullptr;
  if (const auto& n = e.next_view()) {
    nlohmann::json eyes = nlohmann::json::array();
    for (const Eigen::Vector3d& eye : n->eyes_B) eyes.push_back(Vector(eye));
    j["next_view"] = {{"surface", n->surface}, {"template_node", n->template_node}, {"score", n->score},
                      {"look", Vector(n->look_B)}, {"eyes", eyes}};
  }
  return j;
}

std::vector<double> Numbers(const py::handle& h, const char* what) {
  try {
    return h.cast<std::vector<double>>();
  } catch (const py::cast_error&) {
    SEEKSIM_THROW("detection action: " << what << " must be numbers, not " << std::string(py::repr(h)));
  }
}

// 'home', 'stop', (eye, look), {"eye": ..., "look": ...} or six numbers (eye then look).
scenarios::DetectionAction DetectionActionFromPython(const py::handle& action) {
  if (py::isinstance<py::str>(action)) {
    const std::string word = action.cast<std::string>();
    if (word == "home") return scenarios::DetectionAction::Home();
    if (word == "stop") return scenarios::DetectionAction::Stop();
    SEEKSIM_THROW("detection action '" << word << "' is not one: give 'home', 'stop' or a view (eye, look)");
  }
  std::vector<double> eye, look;
  if (py::isinstance<py::dict>(action)) {
    const py::dict d = py::reinterpret_borrow<py::dict>(action);
    SEEKSIM_THROW_UNLESS(d.contains("eye") && d.contains("look"), "detection action: a view's dict has 'eye' and 'look'");
    eye = Numbers(d["eye"], "a view's eye");
    look = Numbers(d["look"], "a view's look point");
  } else if (py::isinstance<py::sequence>(action) && py::len(action) == 2) {
    const py::sequence pair = py::reinterpret_borrow<py::sequence>(action);
    eye = Numbers(pair[0], "a view's eye");
    look = Numbers(pair[1], "a view's look point");
  } else {
    const std::vector<double> six = Numbers(action, "a view (eye, look)");
    SEEKSIM_THROW_UNLESS(six.size() == 6, "detection action: a view is six numbers (eye x, y, z, look x, y, z), not " << six.size());
    eye.assign(six.begin(), six.begin() + 3);
    look.assign(six.begin() + 3, six.end());
  }
  SEEKSIM_THROW_UNLESS(eye.size() == 3 && look.size() == 3,
                       "detection action: a view's eye and look point are 3 numbers each, not " << eye.size() << " and " << look.size());
  return scenarios::DetectionAction::From({eye[0], eye[1], eye[2]}, {look[0], look[1], look[2]});
}

}  // namespace

void BindDetectionTrial(py::module_& m) {
  py::class_<DetectionTrialHandle>(m, "DetectionTrial", "One detection trial a view at a time (Scenario.begin_trial on a detection scenario)")
      .def_property_readonly("index", [](const DetectionTrialHandle& t) { return t.index; })
      .def_property_readonly("done", [](const DetectionTrialHandle& t) {
        t.Check();
        return t.episode->done();
      }, "a view found a target, the views are spent, a stop, or an error")
      .def_property_readonly("error", [](const DetectionTrialHandle& t) {
        t.Check();
        return t.episode->error();
      })
      .def_property_readonly("home_look", [](const DetectionTrialHandle& t) {
        t.Check();
        return Eigen::Vector3d(t.episode->home_look());
      }, "the point the home views aim at (base frame, m)")
      .def_property_readonly("max_plan_eyes", [](const DetectionTrialHandle& t) {
        t.Check();
        return planner::MaxNextViewEyes(t.episode->next_view_options());
      }, "the most eyes a next view lists")
      .def_property_readonly("views_left", [](const DetectionTrialHandle& t) {
        t.Check();
        return t.episode->views_left();
      })
      .def_property_readonly("home_draws_left", [](const DetectionTrialHandle& t) {
        t.Check();
        return t.episode->home_draws_left();
      })
      .def_property_readonly("last", [](const DetectionTrialHandle& t) {
        t.Check();
        return ToPython(LastViewJson(*t.episode));
      }, "the latest view: result ('none', 'unreachable', 'lost', 'scored'), eye, look, detections (as `seeksim detect` writes "
         "them) and next_view (where its scene graph points, after a scored view that found nothing; else None)")
      .def_property_readonly("frame", [](const DetectionTrialHandle& t) -> py::object {
        t.Check();
        const sim::SensorFrame* f = t.episode->last_frame();
        if (f == nullptr) return py::none();
        return py::cast(Frame::Sensor(*f));
      }, "the latest view's frame as the sensor gave it (no labels); None before the first view and for a dropped frame")
      .def("act", [](DetectionTrialHandle& t, const py::handle& action) {
        t.Check();
        const scenarios::DetectionAction a = DetectionActionFromPython(action);
        try {
          return std::string(scenarios::ViewResultName(t.episode->Act(a)));
        } catch (const std::exception& e) {
          RaiseCallbackError(t.raised, e.what());
        }
      }, py::arg("action"), "'home', 'stop' or a view (eye, look); returns what became of it: 'unreachable', 'lost' or 'scored'")
      .def("note", [](DetectionTrialHandle& t, const std::string& message) {
        t.Check();
        t.episode->Note(message);
      }, py::arg("message"), "a line of the trial's record (its messages)")
      .def("finish", [](DetectionTrialHandle& t) {
        t.Check();
        const scenarios::TrialOutcome outcome = t.episode->Finish();
        t.episode.reset();
        nlohmann::json j = scenarios::DetectionTrialJson(std::any_cast<const scenarios::DetectionTrial&>(outcome.record));
        j["seed"] = outcome.seed;
        return ToPython(j);
      }, "once done: the trial scored against ground truth, as the run's JSON records it under \"runs\"");
}

}  // namespace seeksim::python
