// Scenario: a shipped scenario or a YAML file of any kind (the CLI's registry), with settings over its
// fields as `seeksim run`'s flags give them. run() gives the JSON `seeksim run --json` writes; trial(i)
// one trial's record; begin_trial(i) a green-box trial a look at a time, or a detection trial a view at
// a time. A green-box scenario's search policy may be a Python callable: given the search (a dict:
// "open" regions, "last_look", "result", "options"), it returns an open region's index, 'found' or
// 'absent'. An exception it raises ends the run with a RuntimeError naming the trial, chained to it.

#include <pybind11/stl.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "planner/region_search.h"
#include "scenarios/cli/experiment_kinds.h"
#include "scenarios/python/bindings.h"
#include "scenarios/python/detection_trial.h"
#include "scenarios/python/frame.h"
#include "scenarios/python/search.h"
#include "scenarios/trials/detection_experiment.h"
#include "scenarios/trials/green_box_experiment.h"
#include "scenarios/trials/green_box_trial_json.h"
#include "scenarios/trials/region_judge.h"
#include "sim/check.h"

namespace seeksim::python {
namespace {

// A Python value as the text a command-line flag would carry.
std::string FlagText(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::ostringstream text;
    const char* separator = "";
    for (const py::handle& v : value) {
      text << separator << std::string(py::str(v));
      separator = ",";
    }
    return text.str();
  }
  return py::str(value);
}

// The name a Python callable goes by in the run's JSON.
std::string CallableName(const py::object& f) { return py::str(py::getattr(f, "__name__", py::str("python"))); }

double Likelihood(const py::dict& verdict, const char* key, const std::string& name) {
  SEEKSIM_THROW_UNLESS(verdict.contains(key), "detector '" << name << "': its verdict has no '" << key << "'");
  try {
    return verdict[key].cast<double>();
  } catch (const py::cast_error&) {
    SEEKSIM_THROW("detector '" << name << "': '" << key << "' must be a number, not " << std::string(py::repr(verdict[key])));
  }
}

// A verdict from Python: {"given_present": p, "given_absent": q, "estimate": (x, y, z) or {"x", "y", "z", "yaw"}}.
scenarios::RegionVerdict VerdictFromPython(const py::handle& result, const std::string& name) {
  SEEKSIM_THROW_UNLESS(py::isinstance<py::dict>(result), "detector '" << name << "' must return a dict with given_present and "
                                                                       "given_absent (and an estimate where it saw the box), not "
                                                                       << std::string(py::repr(result)));
  const py::dict d = py::reinterpret_borrow<py::dict>(result);
  scenarios::RegionVerdict v;
  v.evidence.given_present = Likelihood(d, "given_present", name);
  v.evidence.given_absent = Likelihood(d, "given_absent", name);
  if (d.contains("estimate") && !d["estimate"].is_none()) {
    const py::object e = d["estimate"];
    detector::fusion::BoxEstimate b;
    try {
      if (py::isinstance<py::dict>(e)) {
        const py::dict ed = py::reinterpret_borrow<py::dict>(e);
        b.centre_B = Eigen::Vector3d(ed["x"].cast<double>(), ed["y"].cast<double>(), ed["z"].cast<double>());
        if (ed.contains("yaw")) b.yaw = ed["yaw"].cast<double>();
      } else {
        const std::vector<double> xyz = e.cast<std::vector<double>>();
        SEEKSIM_THROW_UNLESS(xyz.size() == 3, "detector '" << name << "': an estimate (x, y, z) has 3 numbers, not " << xyz.size());
        b.centre_B = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
      }
    } catch (const py::error_already_set&) {
      SEEKSIM_THROW("detector '" << name << "': the estimate must be (x, y, z) or {x, y, z[, yaw]}, not " << std::string(py::repr(e)));
    } catch (const py::cast_error&) {
      SEEKSIM_THROW("detector '" << name << "': the estimate must be (x, y, z) or {x, y, z[, yaw]}, not " << std::string(py::repr(e)));
    }
    v.location = b;
  }
  return v;
}

// A Python callable as the closed loop's detector: detector(frame, region) -> verdict.
class PythonJudge final : public scenarios::RegionJudge {
 public:
  PythonJudge(py::object detector, std::shared_ptr<std::optional<py::error_already_set>> raised)
      : detector_(std::move(detector)), name_(CallableName(detector_)), raised_(std::move(raised)) {}
  ~PythonJudge() override {
    py::gil_scoped_acquire gil;
    detector_ = py::object();
  }
  std::string name() const override { return name_; }
  scenarios::RegionVerdict Judge(const sim::SensorFrame& frame, const planner::Region& region) override {
    try {
      return VerdictFromPython(detector_(Frame::Sensor(frame), region), name_);
    } catch (py::error_already_set& e) {
      const std::string what = e.what();
      *raised_ = std::move(e);
      SEEKSIM_THROW("the detector raised " << what);
    }
  }

 private:
  py::object detector_;
  std::string name_;
  std::shared_ptr<std::optional<py::error_already_set>> raised_;
};

class Scenario {
 public:
  Scenario(std::string name, scenarios::ExperimentOverrides overrides)
      : name_(std::move(name)), overrides_(std::move(overrides)), experiment_(scenarios::cli::MakeExperiment(name_, overrides_)) {}

  static Scenario Load(const std::string& name_or_path, const py::kwargs& settings) {
    scenarios::ExperimentOverrides v;
    std::map<std::string, std::string> flags;  // a setting's name (or flag) -> its flag
    for (const scenarios::cli::KindSetting& s : scenarios::cli::ExperimentSettings()) {
      flags[s.info.name] = s.info.flag;
      flags[s.info.flag.substr(2)] = s.info.flag;
    }
    for (const auto& [key, value] : settings) {
      const std::string name = py::str(key);
      if (value.is_none()) continue;
      if (name == "noise") v.noise = FlagText(value);
      else if (name == "policy") v.policy = FlagText(value);
      else if (name == "model") v.model_dir = FlagText(value);
      else if (name == "out") v.out_dir = FlagText(value);
      else if (name == "dataset") v.cpt_dataset = FlagText(value);
      else {
        std::string dashed = name;
        std::replace(dashed.begin(), dashed.end(), '_', '-');
        const auto flag = flags.count(name) ? flags.find(name) : flags.find(dashed);
        SEEKSIM_THROW_UNLESS(flag != flags.end(), "Scenario.load: '" << name << "' is not a setting of any scenario kind (seeksim run --help lists them)");
        v.Set(flag->second, FlagText(value));
      }
    }
    return Scenario(name_or_path, std::move(v));
  }

  scenarios::Experiment& experiment() { return *experiment_; }
  const scenarios::Experiment& experiment() const { return *experiment_; }
  scenarios::GreenBoxExperiment& green_box(const char* what) {
    auto* g = dynamic_cast<scenarios::GreenBoxExperiment*>(experiment_.get());
    SEEKSIM_THROW_UNLESS(g, "Scenario." << what << ": scenario '" << experiment_->name() << "' is of kind " << experiment_->kind()
                                        << "; only green_box scenarios search regions");
    return *g;
  }

  // Another seed: the scenario again with it (a seed is a field of the scenario, as --seed is).
  void Reseed(std::uint64_t seed) {
    if (seed == experiment_->seed()) return;
    overrides_.settings.erase(std::remove_if(overrides_.settings.begin(), overrides_.settings.end(),
                                             [](const auto& s) { return s.first == "--seed"; }),
                              overrides_.settings.end());
    overrides_.Set("--seed", std::to_string(seed));
    const int trials = experiment_->trials();
    experiment_ = scenarios::cli::MakeExperiment(name_, overrides_);
    experiment_->set_trials(trials);
  }

  // The search policy for the next run: a name, a Python callable, or None (the scenario's own).
  void UsePolicy(const py::object& policy, std::shared_ptr<std::optional<py::error_already_set>> raised) {
    if (policy.is_none()) {
      if (auto* g = dynamic_cast<scenarios::GreenBoxExperiment*>(experiment_.get())) {
        g->set_policy(planner::MakeSearchPolicy(g->options().policy));
      }
      return;
    }
    scenarios::GreenBoxExperiment& g = green_box("run");
    if (py::isinstance<py::str>(policy)) return g.set_policy(planner::MakeSearchPolicy(policy.cast<std::string>()));
    SEEKSIM_THROW_UNLESS(PyCallable_Check(policy.ptr()), "Scenario.run: policy must be a policy's name, a callable or None");
    g.set_policy(std::make_unique<planner::FunctionPolicy>(
        CallableName(policy),
        [policy, raised](const planner::SearchEpisode& episode) {
          try {
            const py::object action = policy(SearchView(episode));
            return ActionFromPython(action, episode.open().size());
          } catch (py::error_already_set& e) {
            // Kept to be raised again, chained, once the trial loop has unwound.
            const std::string what = e.what();
            *raised = std::move(e);
            SEEKSIM_THROW("the search policy raised " << what);
          }
        }));
  }

  // The detector for the next run: a Python callable, or None (the fusion detector).
  void UseDetector(const py::object& detector, std::shared_ptr<std::optional<py::error_already_set>> raised) {
    if (detector.is_none()) {
      if (auto* g = dynamic_cast<scenarios::GreenBoxExperiment*>(experiment_.get())) g->set_judge(nullptr);
      return;
    }
    scenarios::GreenBoxExperiment& g = green_box("run");
    SEEKSIM_THROW_UNLESS(PyCallable_Check(detector.ptr()), "Scenario.run: detector must be a callable (frame, region) or None");
    g.set_judge(std::make_shared<PythonJudge>(detector, std::move(raised)));
  }

  int Bump() { return ++*generation_; }
  std::shared_ptr<int> generation() const { return generation_; }

 private:
  std::string name_;
  scenarios::ExperimentOverrides overrides_;
  std::unique_ptr<scenarios::Experiment> experiment_;
  std::shared_ptr<int> generation_ = std::make_shared<int>(0);
};

py::object OutcomeRecord(const scenarios::TrialOutcome& o, const scenarios::Experiment& experiment) {
  if (const auto* t = std::any_cast<scenarios::GreenBoxTrial>(&o.record)) {
    nlohmann::json j = scenarios::TrialJson(*t);
    j["seed"] = o.seed;
    return ToPython(j);
  }
  if (const auto* t = std::any_cast<scenarios::DetectionTrial>(&o.record)) {
    nlohmann::json j = scenarios::DetectionTrialJson(*t);
    j["seed"] = o.seed;
    return ToPython(j);
  }
  nlohmann::json j = {{"index", o.index}, {"seed", o.seed}, {"present", o.present}, {"success", o.success},
                      {"false_positives", o.false_positives}, {"missed", o.missed}, {"snapshots", o.snapshots},
                      {"lost_views", o.lost_views}, {"description", o.description}, {"wall_s", o.wall_s}, {"kind", experiment.kind()}};
  if (o.error_mm) j["error_mm"] = *o.error_mm;
  if (!o.error.empty()) j["error"] = o.error;
  return ToPython(j);
}

}  // namespace

void BindScenario(py::module_& m) {
  py::class_<Scenario>(m, "Scenario", "A scenario of any kind (green_box, detection, interaction), as `seeksim run` takes it")
      .def_static("load", &Scenario::Load, py::arg("name_or_path"),
                  "name_or_path: a shipped scenario (st12_green_box, drawer_detection, ...) or a YAML file; keyword settings over "
                  "its fields by name (max_depth=4, trials=30, seed=7, width=320, ...) and noise=, policy=, model=, out=")
      .def_property_readonly("name", [](const Scenario& s) { return s.experiment().name(); })
      .def_property_readonly("kind", [](const Scenario& s) { return s.experiment().kind(); })
      .def_property_readonly("seed", [](const Scenario& s) { return s.experiment().seed(); })
      .def_property_readonly("trials", [](const Scenario& s) { return s.experiment().trials(); })
      .def_property_readonly("search_options", [](Scenario& s) {
        return ToPython(SearchOptionsJson(s.green_box("search_options").options().search));
      }, "a green-box scenario's search options, as a trial's search has them under \"options\"")
      .def_property_readonly("image_size", [](Scenario& s) {
        if (const auto* d = dynamic_cast<const scenarios::DetectionExperiment*>(&s.experiment())) {
          return std::make_pair(d->scenario().width, d->scenario().height);
        }
        const auto& view = s.green_box("image_size").options().view;
        return std::make_pair(view.width, view.height);
      }, "a green-box scenario's snapshots or a detection scenario's views: (width, height)")
      .def(
          "run",
          [](Scenario& s, std::optional<int> trials, std::optional<std::uint64_t> seed, const py::object& policy,
             const py::object& detector, bool progress) {
            if (seed) s.Reseed(*seed);
            if (trials) s.experiment().set_trials(*trials);
            auto raised = std::make_shared<std::optional<py::error_already_set>>();
            s.UsePolicy(policy, raised);
            s.UseDetector(detector, raised);
            s.Bump();
            std::ostringstream quiet;
            try {
              return ToPython(s.experiment().Run(progress ? static_cast<std::ostream&>(std::cerr) : quiet).json);
            } catch (const std::exception& e) {
              RaiseCallbackError(raised, e.what());
            }
          },
          py::arg("trials") = py::none(), py::arg("seed") = py::none(), py::arg("policy") = py::none(),
          py::arg("detector") = py::none(), py::arg("progress") = false,
          "every trial; the scorecard as `seeksim run --json` writes it")
      .def(
          "trial",
          [](Scenario& s, int index, const py::object& policy, const py::object& detector) {
            auto raised = std::make_shared<std::optional<py::error_already_set>>();
            s.UsePolicy(policy, raised);
            s.UseDetector(detector, raised);
            s.Bump();
            SEEKSIM_THROW_UNLESS(index >= 0 && index < s.experiment().trials(),
                                 "Scenario.trial: " << index << " is not one of its " << s.experiment().trials() << " trials");
            try {
              return OutcomeRecord(s.experiment().RunTrial(index), s.experiment());
            } catch (const std::exception& e) {
              RaiseCallbackError(raised, e.what());
            }
          },
          py::arg("index"), py::arg("policy") = py::none(), py::arg("detector") = py::none(), "trial `index` alone (from the run's seed and the index), its record")
      .def(
          "begin_trial",
          [](Scenario& s, int index, const py::object& detector) -> py::object {
            if (auto* d = dynamic_cast<scenarios::DetectionExperiment*>(&s.experiment())) {
              SEEKSIM_THROW_UNLESS(detector.is_none(), "Scenario.begin_trial: a detection scenario's detector is the graph detector");
              DetectionTrialHandle h;
              h.kind = "DetectionTrial";
              h.index = index;
              h.episode = d->BeginTrial(index);
              h.generation = s.generation();
              h.born = s.Bump();
              return py::cast(std::move(h));
            }
            auto* g = dynamic_cast<scenarios::GreenBoxExperiment*>(&s.experiment());
            SEEKSIM_THROW_UNLESS(g, "Scenario.begin_trial: scenario '" << s.experiment().name() << "' is of kind " << s.experiment().kind()
                                                                      << "; only green_box and detection scenarios play a trial a step at a time");
            GreenBoxTrialHandle h;
            h.kind = "GreenBoxTrial";
            h.raised = std::make_shared<std::optional<py::error_already_set>>();
            s.UseDetector(detector, h.raised);
            h.index = index;
            h.episode = g->BeginTrial(index);
            h.generation = s.generation();
            h.born = s.Bump();
            return py::cast(std::move(h));
          },
          py::arg("index"), py::arg("detector") = py::none(), py::keep_alive<0, 1>(),
          "a green-box trial a look at a time (what GreenBoxSearchEnv steps) or a detection trial a view at a time (what "
          "ActiveViewEnv steps); the scenario plays one trial at a time");
}

}  // namespace seeksim::python
