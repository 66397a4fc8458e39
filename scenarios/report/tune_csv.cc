#include "scenarios/report/tune_csv.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "sim/check.h"

namespace seeksim::scenarios {
namespace {

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ls(line);
  for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

int TuneCsv::Column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  SEEKSIM_THROW_UNLESS(it != columns.end(), source << ": no column '" << name << "'");
  return static_cast<int>(it - columns.begin()) + 1;
}

bool TuneCsv::Finite(size_t r, const std::vector<int>& wanted) const {
  for (int c : wanted) {
    const std::string& cell = rows.at(r).at(static_cast<size_t>(c - 1));
    char* end = nullptr;
    const double v = std::strtod(cell.c_str(), &end);
    if (cell.empty() || end != cell.c_str() + cell.size() || !std::isfinite(v)) return false;
  }
  return true;
}

TuneCsv ParseTuneCsv(const std::string& text, const std::string& source) {
  TuneCsv t;
  t.source = source;
  std::istringstream in(text);
  std::string header;
  SEEKSIM_THROW_UNLESS(std::getline(in, header) && !header.empty(), source << ": empty, no header line");
  if (header.back() == '\r') header.pop_back();
  t.columns = Cells(header);
  for (const char* required : {"snapshots_mean", "error_mm_median", "success_rate", "pareto"}) t.Column(required);
  int line_number = 1;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells = Cells(line);
    SEEKSIM_THROW_UNLESS(cells.size() == t.columns.size(), source << ": line " << line_number << " has " << cells.size()
                                                                  << " cells where the header has " << t.columns.size());
    // The measured columns hold numbers (nan where a point had no success); pareto 0 or 1.
    for (const char* name : {"snapshots_mean", "error_mm_median", "success_rate", "pareto"}) {
      const std::string& cell = cells[static_cast<size_t>(t.Column(name) - 1)];
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      const bool number = !cell.empty() && end == cell.c_str() + cell.size();
      const bool ok = std::string(name) == "pareto" ? number && (v == 0 || v == 1) : number;
      SEEKSIM_THROW_UNLESS(ok, source << ": line " << line_number << ": column '" << name << "' = '" << cell.substr(0, 32) << "' is not "
                                      << (std::string(name) == "pareto" ? "0 or 1" : "a number"));
    }
    t.rows.push_back(std::move(cells));
  }
  return t;
}

}  // namespace seeksim::scenarios
