#pragma once
// Disjoint sets over 0..n-1 as a parent array (parent[i] == i at a root): the
// root of i's set, halving the path on the way. The segmentation backends join
// their planes with it.

#include <numeric>
#include <vector>

namespace seeksim::detector::graph {

// n singletons.
inline std::vector<int> Singletons(int n) {
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  return parent;
}

inline int Root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace seeksim::detector::graph
