#include "scenarios/trials/calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "sim/check.h"

namespace seeksim::scenarios {

CalibrationReport Calibrate(const std::vector<GreenBoxTrial>& runs, int bins) {
  SEEKSIM_THROW_UNLESS(bins >= 1 && bins <= 100, "calibration: --bins = " << bins << " must be in [1, 100]");
  CalibrationReport r;
  r.trials = static_cast<int>(runs.size());
  r.bins.resize(bins);
  for (int b = 0; b < bins; ++b) r.bins[b].low = static_cast<double>(b) / bins, r.bins[b].high = static_cast<double>(b + 1) / bins;
  std::vector<double> sum_p(bins, 0), sum_y(bins, 0);
  double squared = 0;
  for (const GreenBoxTrial& t : runs) {
    for (const planner::SearchStep& s : t.result.steps) {
      if (s.outcome == planner::RegionOutcome::kUnreachable || !s.scores || !std::isfinite(s.probability)) continue;
      const double p = std::clamp(s.probability, 0.0, 1.0);
      const bool y = t.present && s.region.Contains(t.truth.head<2>());
      const int b = std::min(bins - 1, static_cast<int>(p * bins));
      ++r.bins[b].looks;
      sum_p[b] += p;
      sum_y[b] += y;
      squared += (p - y) * (p - y);
      ++r.looks;
      r.holding += y;
    }
  }
  for (int b = 0; b < bins; ++b) {
    CalibrationBin& bin = r.bins[b];
    if (bin.looks == 0) continue;
    bin.mean_posterior = sum_p[b] / bin.looks;
    bin.observed = sum_y[b] / bin.looks;
    r.ece += static_cast<double>(bin.looks) / r.looks * std::abs(bin.mean_posterior - bin.observed);
  }
  r.brier = r.looks > 0 ? squared / r.looks : 0;
  return r;
}

CalibrationReport RunCalibration(const GreenBoxTrialOptions& o, const std::string& profile, int bins, std::ostream& progress) {
  SEEKSIM_THROW_UNLESS(bins >= 1 && bins <= 100, "calibration: --bins = " << bins << " must be in [1, 100]");
  const GreenBoxSummary s = RunGreenBoxTrials(o, progress);
  CalibrationReport r = Calibrate(s.runs, bins);
  r.scenario = o.scenario;
  r.profile = profile;
  r.seed = o.seed;
  return r;
}

std::string FormatCalibration(const CalibrationReport& r) {
  std::ostringstream os;
  os << r.scenario << " as " << r.profile << ": " << r.looks << " looks over " << r.trials << " trials (seed " << r.seed << "), "
     << r.holding << " of them at the box\n";
  char line[160];
  std::snprintf(line, sizeof line, "  %-13s %7s %15s %10s\n", "posterior", "looks", "mean posterior", "observed");
  os << line;
  for (const CalibrationBin& b : r.bins) {
    if (b.looks == 0) {
      std::snprintf(line, sizeof line, "  [%.2f, %.2f%c %7d %15s %10s\n", b.low, b.high, b.high >= 1 ? ']' : ')', 0, "-", "-");
    } else {
      std::snprintf(line, sizeof line, "  [%.2f, %.2f%c %7d %15.3f %10.3f\n", b.low, b.high, b.high >= 1 ? ']' : ')', b.looks,
                    b.mean_posterior, b.observed);
    }
    os << line;
  }
  std::snprintf(line, sizeof line, "  expected calibration error (ece) %.4f\n  Brier score %.4f\n", r.ece, r.brier);
  os << line;
  return os.str();
}

nlohmann::json CalibrationJson(const CalibrationReport& r) {
  nlohmann::json bins = nlohmann::json::array();
  for (const CalibrationBin& b : r.bins) {
    bins.push_back({{"low", b.low}, {"high", b.high}, {"looks", b.looks}, {"mean_posterior", b.mean_posterior}, {"observed", b.observed}});
  }
  return {{"scenario", r.scenario}, {"profile", r.profile}, {"seed", r.seed},   {"trials", r.trials}, {"looks", r.looks},
          {"holding", r.holding},   {"ece", r.ece},         {"brier", r.brier}, {"bins", bins}};
}

}  // namespace seeksim::scenarios
