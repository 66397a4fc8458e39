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

// For each cut-off of `grid`, the fraction of `scores` below it, each score inside (0, 1) spread by
// a Gaussian of `sigma`.
std::vector<double> FractionBelow(const std::vector<double>& scores, const std::vector<double>& grid, double sigma) {
  std::vector<double> below(grid.size(), 0.0);
  for (double x : scores) {
    for (size_t g = 0; g < grid.size(); ++g) {
      if (x <= 0) below[g] += 1;
      else if (x < 1) below[g] += 0.5 * std::erfc((x - grid[g]) / (sigma * std::sqrt(2.0)));
    }
  }
  for (double& b : below) b /= static_cast<double>(scores.size());
  return below;
}

// Mutual information of level and class for the levels [0, a), [a, b), [b, c), [c, 1] given the
// fraction of each class below each cut-off (the classes weigh half each).
double Information(const std::vector<double>& present, const std::vector<double>& absent, size_t a, size_t b, size_t c) {
  const double p[] = {present[a], present[b] - present[a], present[c] - present[b], 1 - present[c]};
  const double q[] = {absent[a], absent[b] - absent[a], absent[c] - absent[b], 1 - absent[c]};
  double info = 0;
  for (int k = 0; k < 4; ++k) {
    const double level = 0.5 * (p[k] + q[k]);
    if (p[k] > 1e-12) info += 0.5 * p[k] * std::log(p[k] / level);
    if (q[k] > 1e-12) info += 0.5 * q[k] * std::log(q[k] / level);
  }
  return info;
}
}  // namespace

LevelThresholds LearnLevelThresholds(std::vector<double> present, std::vector<double> absent, double smoothing) {
  SEEKSIM_THROW_UNLESS(!present.empty() && !absent.empty(), "LearnLevelThresholds: " << present.size() << " present and "
                                                                << absent.size() << " absent samples (both are needed)");
  SEEKSIM_THROW_UNLESS(smoothing > 0 && smoothing < 1, "LearnLevelThresholds: smoothing = " << smoothing << " must be in (0, 1)");
  std::vector<double> grid = {0.001};
  for (int k = 1; k <= 200; ++k) grid.push_back(k * 0.005);
  const std::vector<double> p = FractionBelow(present, grid, smoothing), q = FractionBelow(absent, grid, smoothing);
  double best = -1;
  size_t cut[3] = {0, 1, 2};
  for (size_t a = 0; a < grid.size(); ++a) {
    for (size_t b = a + 1; b < grid.size(); ++b) {
      for (size_t c = b + 1; c < grid.size(); ++c) {
        const double info = Information(p, q, a, b, c);
        if (info > best + 1e-12) best = info, cut[0] = a, cut[1] = b, cut[2] = c;
      }
    }
  }
  // Each cut-off to the middle of the stretch of grid over which, the others held, the information
  // stays within 0.1% of the best: the middle of the valley between two clusters, not its edge.
  auto stretch = [&](int k) {
    size_t at[3] = {cut[0], cut[1], cut[2]};
    const size_t lowest = k == 0 ? 0 : cut[k - 1] + 1, highest = k == 2 ? grid.size() - 1 : cut[k + 1] - 1;
    size_t from = cut[k], to = cut[k];
    auto close = [&](size_t g) {
      at[k] = g;
      return Information(p, q, at[0], at[1], at[2]) >= best - 1e-3 * std::abs(best);
    };
    while (from > lowest && close(from - 1)) --from;
    while (to < highest && close(to + 1)) ++to;
    return std::pair<size_t, size_t>(from, to);
  };
  for (int k = 0; k < 3; ++k) {
    const auto [from, to] = stretch(k);
    cut[k] = (from + to) / 2;
  }
  // Where no sample of either class reaches Found, splitting the top of the scores between Likely and
  // Found told nothing apart: Found then starts as low as the information allows, so that it holds the
  // scores the sensor is surest of (as Tables 1-3 count them) rather than none.
  const double top = std::max(*std::max_element(present.begin(), present.end()), *std::max_element(absent.begin(), absent.end()));
  if (top < grid[cut[2]]) cut[2] = stretch(2).first;
  double t[3] = {grid[cut[0]], grid[cut[1]], grid[cut[2]]};
  t[2] = std::max(t[2], Quantile(absent, 0.995) + 0.001);
  t[0] = std::clamp(t[0], 0.001, 0.998);
  t[1] = std::clamp(t[1], t[0] + 0.001, 0.999);
  t[2] = std::clamp(t[2], t[1] + 0.001, 1.0);
  return {t[0], t[1], t[2]};
}

}  // namespace seeksim::detector::fusion
