#pragma once
// Order statistics shared by the measuring verbs.

#include <algorithm>
#include <cmath>
#include <vector>

namespace seeksim::scenarios {

// The element at index n/2 of the sorted values (upper median); 0 when empty.
inline double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The smallest value with at least a fraction q of the values at or below it; 0 when empty.
inline double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(std::ceil(q * v.size())) - (q > 0 ? 1 : 0))];
}

}  // namespace seeksim::scenarios
