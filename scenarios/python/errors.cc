// seeksim's errors as Python's: a file, scene or scenario that does not exist is FileNotFoundError,
// a bad input (a field, a value, a camera) ValueError, a simulation that could not go on RuntimeError;
// each with the message the CLI prints.

#include "sim/check.h"
#include "sim/simulation_error.h"
#include "scenarios/python/bindings.h"

namespace seeksim::python {

void BindErrors(py::module_&) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const NotFound& e) {
      PyErr_SetString(PyExc_FileNotFoundError, e.what());
    } catch (const sim::SimulationError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    } catch (const Error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
}

}  // namespace seeksim::python
