#pragma once
// Seed 001 discretizes each sensor's score into four levels before fusion.

#include <array>
#include <string>
#include <vector>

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

// Cut-offs learned from the scores of present and absent training samples.
// Each lies halfway between a quantile of the absent scores and one of the
// present scores, so that Rejected holds most absent samples and Found most
// present ones:
//   unlikely: absent 90% and present 1%;   likely: absent 97% and present 3%;
//   found:    absent 99% and present 10%, and at least 0.001 above the
//             absent 99.5%: at most one absent sample in 200 is Found, even
//             when look-alikes share a score with far views of the target;
// then each is kept at least 0.001 above the one before (a score of 0 is
// always Rejected). Throws when either class has no sample.
LevelThresholds LearnLevelThresholds(std::vector<double> present, std::vector<double> absent);

}  // namespace seeksim::detector::fusion
