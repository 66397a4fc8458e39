#pragma once
// The CSV that `seeksim tune` writes (tune.csv), read back for the report: a header of column names
// and one row per sweep point, every row as wide as the header.

#include <string>
#include <vector>

namespace seeksim::scenarios {

struct TuneCsv {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  // The 1-based index of column `name` (gnuplot's numbering); throws naming the file when absent.
  int Column(const std::string& name) const;
  // Whether row `r` has a finite number in each of `columns` (1-based).
  bool Finite(size_t r, const std::vector<int>& columns) const;
  std::string source;
};

// Throws naming `source` and the line of a row of another width, an empty file, or a header that
// lacks snapshots_mean, error_mm_median, success_rate or pareto.
TuneCsv ParseTuneCsv(const std::string& text, const std::string& source);

}  // namespace seeksim::scenarios
