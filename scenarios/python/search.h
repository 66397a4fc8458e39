#pragma once
// What the search and scenario bindings share: a Python action as a search action, and the handle of a
// green-box trial played a look at a time (trial_handle.h).

#include <pybind11/pybind11.h>

#include <cstddef>
#include <nlohmann/json.hpp>
#include <memory>
#include <optional>
#include <string>

#include "planner/search_episode.h"
#include "scenarios/python/trial_handle.h"
#include "scenarios/trials/green_box_episode.h"

namespace seeksim::python {

namespace py = pybind11;

// The search now, as a dict that owns its contents: "open" (a list of Region), "last_look", "result",
// "options" and "done" (what a Python search policy is given, and GreenBoxTrial.search).
py::dict SearchView(const planner::SearchEpisode& episode);

// The search's options as "options" has them: every field of planner::SearchOptionsSchema() under its
// name (the initial split as initial_rows and initial_cols), and the workspace.
nlohmann::json SearchOptionsJson(const planner::SearchOptions& options);

// An open region's index (an int below `open`), 'found' or 'absent'; throws seeksim::Error otherwise.
planner::SearchAction ActionFromPython(const py::handle& action, std::size_t open);

// Inside a catch block: raises the Python exception a callback (a policy, a detector) raised and left in
// `raised` again, as RuntimeError(`message`) chained to it; rethrows the exception being handled when
// there is none.
[[noreturn]] void RaiseCallbackError(const std::shared_ptr<std::optional<py::error_already_set>>& raised, const std::string& message);

using GreenBoxTrialHandle = TrialHandle<scenarios::GreenBoxEpisode>;

}  // namespace seeksim::python
