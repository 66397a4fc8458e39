#pragma once
// The handle of a trial played a step at a time from Python (a green-box trial a look at a time, a
// detection trial a view at a time): its episode and the generation of its scenario's scene it was laid
// out in. A scenario plays one trial at a time, so a handle whose scenario has laid out another since
// refuses every call.

#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace seeksim::python {

namespace py = pybind11;

template <class Episode>
struct TrialHandle {
  const char* kind = "Trial";  // the Python class's name, for its messages
  int index = 0;
  std::shared_ptr<std::optional<py::error_already_set>> raised;  // what its Python callback raised
  std::unique_ptr<Episode> episode;
  std::shared_ptr<int> generation;
  int born = 0;
  // Throws RuntimeError when finished or outdated.
  void Check() const {
    if (!episode) throw std::runtime_error(std::string(kind) + ": this trial is finished");
    if (*generation != born) {
      throw std::runtime_error(std::string(kind) + ": its scenario has laid out another trial since (a scenario plays one trial at a time)");
    }
  }
};

}  // namespace seeksim::python
