#pragma once
// The values of a swept parameter as written on the command line:
//   NAME=a,b,c        a list
//   NAME=lo:hi        integers lo, lo+1, ..., hi
//   NAME=lo:hi:step   lo, lo+step, ... up to hi (within step/1000)
// Used by `seeksim robustness --fault` and `seeksim tune --param`.

#include <string>
#include <vector>

namespace seeksim::scenarios {

struct SweptParameter {
  std::string name;
  std::vector<double> values;
};

// Throws naming the argument on a missing '=', an empty or non-numeric value, a step <= 0 or lo > hi.
SweptParameter ParseSweptParameter(const std::string& argument, const std::string& flag);

}  // namespace seeksim::scenarios
