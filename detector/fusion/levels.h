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

// Cut-offs learned from the scores of present and absent training samples
// (supervised discretization): the three cut-offs, on a grid of 0.005 over
// (0, 1], whose four levels keep the most information about the class (the
// mutual information between level and class, each class weighing the same).
// Scores strictly inside (0, 1) count smoothed by a Gaussian of `smoothing`,
// so that a cut falls in the valley between two clusters of scores (the box's
// print and a look-alike's); then each cut-off moves to the middle of the
// stretch over which the information stays within 0.1% of the best, so that
// it lies mid-valley rather than against the last sample of one cluster
// (except that Found, where no sample would reach it, starts at the bottom of
// its stretch instead: an empty top level keeps nothing); 0 and 1 are exact. Then Found is kept at least 0.001 above the absent 99.5%
// (at most one absent sample in 200 is Found, even when a look-alike shares a
// score with far views of the target), and each cut-off at least 0.001 above
// the one before (a score of 0 is always Rejected). Throws when either class
// has no sample.
LevelThresholds LearnLevelThresholds(std::vector<double> present, std::vector<double> absent, double smoothing = 0.01);

}  // namespace seeksim::detector::fusion
