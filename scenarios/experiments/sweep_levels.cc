#include "scenarios/experiments/sweep_levels.h"

#include <cmath>
#include <sstream>

#include "sim/check.h"

namespace seeksim::scenarios {
namespace {

double ParseNumber(const std::string& text, const std::string& argument, const std::string& flag) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  SEEKSIM_THROW_UNLESS(used == text.size() && !text.empty() && std::isfinite(v),
                       flag << " " << argument << ": '" << text << "' is not a number");
  return v;
}

std::vector<std::string> Split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, sep)) parts.push_back(part);
  if (!text.empty() && text.back() == sep) parts.emplace_back();
  return parts;
}

}  // namespace

SweptParameter ParseSweptParameter(const std::string& argument, const std::string& flag) {
  const size_t eq = argument.find('=');
  SEEKSIM_THROW_UNLESS(eq != std::string::npos && eq > 0 && eq + 1 < argument.size(),
                       flag << " " << argument << ": expected NAME=VALUES (a,b,c or lo:hi or lo:hi:step)");
  SweptParameter p;
  p.name = argument.substr(0, eq);
  const std::string values = argument.substr(eq + 1);
  if (values.find(':') != std::string::npos) {
    const std::vector<std::string> r = Split(values, ':');
    SEEKSIM_THROW_UNLESS(r.size() == 2 || r.size() == 3, flag << " " << argument << ": a range is lo:hi or lo:hi:step");
    const double lo = ParseNumber(r[0], argument, flag), hi = ParseNumber(r[1], argument, flag);
    const double step = r.size() == 3 ? ParseNumber(r[2], argument, flag) : 1.0;
    SEEKSIM_THROW_UNLESS(step > 0 && lo <= hi, flag << " " << argument << ": needs lo <= hi and a step > 0");
    SEEKSIM_THROW_UNLESS((hi - lo) / step <= 10000, flag << " " << argument << ": more than 10000 values");
    for (int k = 0; lo + k * step <= hi + step / 1000; ++k) p.values.push_back(lo + k * step);
  } else {
    for (const std::string& v : Split(values, ',')) p.values.push_back(ParseNumber(v, argument, flag));
  }
  return p;
}

}  // namespace seeksim::scenarios
