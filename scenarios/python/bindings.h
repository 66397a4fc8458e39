#pragma once
// The Python module's parts, one per bound concept, and what they share. Every
// call holds the interpreter lock: the process has one GL context, so two
// Python threads may use two scenes, one call at a time.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>  // in every part: a type converts the same way everywhere

#include <nlohmann/json.hpp>
#include <string>

namespace seeksim::python {

namespace py = pybind11;

void BindErrors(py::module_& m);    // seeksim::NotFound, Error, SimulationError as Python exceptions
void BindFrame(py::module_& m);     // Frame: images as NumPy arrays sharing the frame's memory
void BindScene(py::module_& m);     // Scene: a shipped scene or MJCF file, rendered
void BindSearch(py::module_& m);    // Region, the search episode, a green-box trial a look at a time
void BindDetectionTrial(py::module_& m);  // a detection trial a view at a time
void BindScenario(py::module_& m);  // Scenario: load, run, trial, a Python search policy
void BindDetectors(py::module_& m); // GraphDetector, FusionDetector

// A JSON value as the Python object json.loads makes of it (dict, list, str, int, float, bool, None).
py::object ToPython(const nlohmann::json& j);

}  // namespace seeksim::python
