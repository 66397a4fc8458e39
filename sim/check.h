#pragma once
// One throw-unless macro for the whole project: it names the condition, the
// function and a message built from stream operands, and throws
// std::runtime_error. Used at every input boundary and for misuse.
//
//   SEEKSIM_THROW_UNLESS(width <= max_width,
//                        "width " << width << " exceeds offscreen buffer " << max_width);

#include <sstream>
#include <stdexcept>
#include <string>

namespace seeksim {

// Errors at input boundaries (files, fields, values) and API misuse.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A file, scene or scenario named at an input boundary that does not exist (the Python module raises
// FileNotFoundError for it; the CLI reports it as any other Error).
class NotFound : public Error {
 public:
  using Error::Error;
};

// A number as an error message shows it: as written, with up to 15 significant digits
// (2147483647, not 2.14748e+09; 0.3, not 0.29999999999999999).
inline std::string ExactNumber(double v) {
  std::ostringstream os;
  os.precision(15);
  os << v;
  return os.str();
}

namespace internal {
[[noreturn]] inline void ThrowFailedCheck(const char* condition, const char* function,
                                          const std::string& message) {
  std::ostringstream os;
  os << message << " [" << function << ": " << condition << " failed]";
  throw Error(os.str());
}
}  // namespace internal

}  // namespace seeksim

// Unconditional form, for the end of a chain of cases: names the function.
#define SEEKSIM_THROW(message)                                                    \
  do {                                                                            \
    std::ostringstream seeksim_check_os_;                                         \
    seeksim_check_os_ << message << " [" << __func__ << "]";                      \
    throw ::seeksim::Error(seeksim_check_os_.str());                              \
  } while (false)

// SEEKSIM_THROW_UNLESS for a named file that does not exist: throws seeksim::NotFound.
#define SEEKSIM_NOT_FOUND_UNLESS(condition, message)                              \
  do {                                                                            \
    if (!(condition)) {                                                           \
      std::ostringstream seeksim_check_os_;                                       \
      seeksim_check_os_ << message << " [" << __func__ << "]";                    \
      throw ::seeksim::NotFound(seeksim_check_os_.str());                         \
    }                                                                             \
  } while (false)

#define SEEKSIM_THROW_UNLESS(condition, message)                                  \
  do {                                                                            \
    if (!(condition)) {                                                           \
      std::ostringstream seeksim_check_os_;                                       \
      seeksim_check_os_ << message;                                               \
      ::seeksim::internal::ThrowFailedCheck(#condition, __func__,                 \
                                            seeksim_check_os_.str());             \
    }                                                                             \
  } while (false)
