#pragma once
// A progress line for long runs: done/total, rate and ETA. On a terminal it
// redraws one line; elsewhere (CI logs) it prints a line at every tenth.

#include <chrono>
#include <ostream>
#include <string>

namespace seeksim::scenarios {

class ProgressBar {
 public:
  // `already`: items done by an earlier run (resumed), not counted in the rate.
  ProgressBar(std::ostream& out, std::string what, int total, int already = 0, bool terminal = false);
  void Update(int done);
  void Finish();

 private:
  std::ostream& out_;
  std::string what_;
  int total_, already_, last_tenth_ = -1;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace seeksim::scenarios
