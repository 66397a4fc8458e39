#pragma once
// Seed 001 discretizes each sensor's score into four levels before fusion.

#include <array>
#include <string>

namespace seeksim::detector::fusion {

enum class Level { kRejected = 0, kUnlikely = 1, kLikely = 2, kFound = 3 };
inline constexpr int kNumLevels = 4;
inline constexpr std::array<const char*, kNumLevels> kLevelNames = {"Rejected", "Unlikely", "Likely", "Found"};

// Cut-offs on a score in [0, 1]: below `unlikely` is Rejected, below `likely`
// Unlikely, below `found` Likely, else Found.
struct LevelThresholds {
  double unlikely = 0.15;
  double likely = 0.4;
  double found = 0.7;
  // Throws naming `field` unless 0 <= unlikely <= likely <= found <= 1.
  void Validate(const std::string& field) const;
};

Level Discretize(double score, const LevelThresholds& thresholds);

}  // namespace seeksim::detector::fusion
