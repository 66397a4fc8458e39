#include "detector/fusion/levels.h"

#include <cmath>

#include "sim/check.h"

namespace seeksim::detector::fusion {

void LevelThresholds::Validate(const std::string& field) const {
  SEEKSIM_THROW_UNLESS(std::isfinite(unlikely) && std::isfinite(likely) && std::isfinite(found) &&
                           0 <= unlikely && unlikely <= likely && likely <= found && found <= 1,
                       field << " = {unlikely " << unlikely << ", likely " << likely << ", found " << found
                             << "} must satisfy 0 <= unlikely <= likely <= found <= 1");
}

Level Discretize(double score, const LevelThresholds& t) {
  if (!(score >= t.unlikely)) return Level::kRejected;  // NaN scores are rejections
  if (score < t.likely) return Level::kUnlikely;
  if (score < t.found) return Level::kLikely;
  return Level::kFound;
}

}  // namespace seeksim::detector::fusion
