#pragma once
// The seed of item `index` (a trial, a dataset frame) of a run seeded with
// `seed`: SplitMix64 of the pair, so that any item can be drawn on its own, by
// any worker or shard, and still be the same as in a single sequential run.

#include <cstdint>

namespace seeksim::scenarios {

inline std::uint64_t DerivedSeed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + index + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace seeksim::scenarios
