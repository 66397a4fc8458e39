#pragma once
// The message of the seeksim::Error a call throws, for tests of what bad input is told.

#include <string>

#include "sim/check.h"

namespace seeksim::testing {

// e.what() of the seeksim::Error that f() throws; "no error" when it throws none.
template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace seeksim::testing
