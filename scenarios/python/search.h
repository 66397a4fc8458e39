#pragma once
// What the search and scenario bindings share: a Python action as a search action, and the handle of a
// green-box trial played a look at a time.

#include <pybind11/pybind11.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "planner/search_episode.h"
#include "scenarios/trials/green_box_episode.h"

namespace seeksim::python {

namespace py = pybind11;

// The search now, as a dict that owns its contents: "open" (a list of Region), "last_look", "result",
// "options" and "done" (what a Python search policy is given, and GreenBoxTrial.search).
py::dict SearchView(const planner::SearchEpisode& episode);

// An open region's index (an int below `open`), 'found' or 'absent'; throws seeksim::Error otherwise.
planner::SearchAction ActionFromPython(const py::handle& action, std::size_t open);

// Inside a catch block: raises the Python exception a callback (a policy, a detector) raised and left in
// `raised` again, as RuntimeError(`message`) chained to it; rethrows the exception being handled when
// there is none.
[[noreturn]] void RaiseCallbackError(const std::shared_ptr<std::optional<py::error_already_set>>& raised, const std::string& message);

// A trial's episode and the generation of its scenario's scene it was laid out in: the scenario plays
// one trial at a time, so a handle whose scenario has laid out another since refuses every call.
struct GreenBoxTrialHandle {
  int index = 0;
  std::shared_ptr<std::optional<py::error_already_set>> raised;  // what its Python detector raised
  std::unique_ptr<scenarios::GreenBoxEpisode> episode;
  std::shared_ptr<int> generation;
  int born = 0;
  void Check() const;  // throws RuntimeError when finished or outdated
};

}  // namespace seeksim::python
