#pragma once
// What ends one closed-loop trial as an error, as an outcome of the experiment
// rather than a bug: the simulation could not go on (MuJoCo warned during a
// step, the state became non-finite) or the trial's world could not be laid
// out. An experiment records such a trial as an error (the scorecard's
// trial_errors, and `seeksim run` exits 2) and runs the others. Every other
// exception in a trial is a bug or a bad input: it stops the run, naming the
// trial and its seed. An injected fault (sim::InjectedFault) is neither: it
// loses one view.

#include <sstream>

#include "sim/check.h"

namespace seeksim::sim {

class SimulationError : public Error {
 public:
  using Error::Error;
};

}  // namespace seeksim::sim

// Throws sim::SimulationError with the message (stream operands) unless `condition` holds.
#define SEEKSIM_SIMULATION_UNLESS(condition, message)                             \
  do {                                                                            \
    if (!(condition)) {                                                           \
      std::ostringstream seeksim_check_os_;                                       \
      seeksim_check_os_ << message << " [" << __func__ << "]";                    \
      throw ::seeksim::sim::SimulationError(seeksim_check_os_.str());             \
    }                                                                             \
  } while (false)
