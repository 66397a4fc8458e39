#include "detector/fusion/levels.h"

#include <algorithm>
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

namespace {
double Quantile(std::vector<double>& v, double q) {
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * v.size()));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}
}  // namespace

LevelThresholds LearnLevelThresholds(std::vector<double> present, std::vector<double> absent) {
  SEEKSIM_THROW_UNLESS(!present.empty() && !absent.empty(), "LearnLevelThresholds: " << present.size() << " present and "
                                                                << absent.size() << " absent samples (both are needed)");
  const double cut[3][2] = {{0.90, 0.01}, {0.97, 0.03}, {0.99, 0.10}};
  double t[3];
  for (int k = 0; k < 3; ++k) t[k] = 0.5 * (Quantile(absent, cut[k][0]) + Quantile(present, cut[k][1]));
  t[2] = std::max(t[2], Quantile(absent, 0.995) + 0.001);
  t[0] = std::clamp(t[0], 0.001, 0.998);
  t[1] = std::clamp(t[1], t[0] + 0.001, 0.999);
  t[2] = std::clamp(t[2], t[1] + 0.001, 1.0);
  return {t[0], t[1], t[2]};
}

}  // namespace seeksim::detector::fusion
