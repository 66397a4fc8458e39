// The Python module `seeksim` (its compiled part, seeksim._seeksim): a second front end beside
// scenarios/cli/ over the same rooms. scenarios/python/seeksim/ holds its Python part.

#include <pybind11/pybind11.h>

#include "scenarios/datasets/worker_processes.h"
#include "scenarios/experiments/build_info.h"
#include "scenarios/python/bindings.h"

PYBIND11_MODULE(_seeksim, m) {
  namespace py = pybind11;
  using namespace seeksim::python;
  m.doc() = "seeksim: the simulation-in-the-loop testbed of seeds 000 and 001, from Python";
  m.attr("git_revision") = seeksim::scenarios::kGitRevision;
  // Worker processes run the seeksim CLI's verbs; in python3, /proc/self/exe is the interpreter.
  seeksim::scenarios::SetWorkerProgram(SEEKSIM_CLI);
  m.attr("cli") = SEEKSIM_CLI;
  BindErrors(m);
  BindFrame(m);
  BindScene(m);
  BindSearch(m);
  BindDetectionTrial(m);
  BindScenario(m);
  BindDetectors(m);
}
