#pragma once
// Wall-clock time since a steady_clock point, in seconds: what the detectors' timed readings, the
// order learners and the benchmarks measure.

#include <chrono>

namespace seeksim::sim {

inline double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace seeksim::sim
