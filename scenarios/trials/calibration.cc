#include "scenarios/trials/calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <tuple>
#include <utility>

#include "sim/check.h"

namespace seeksim::scenarios {

namespace {

// ECE and Brier score of forecasts `p` against outcomes `y`, in `bins` equal bins; the bins' figures into
// `out` where given.
std::pair<double, double> Score(const std::vector<double>& p, const std::vector<bool>& y, int bins, std::vector<CalibrationBin>* out) {
  std::vector<double> sum_p(bins, 0), sum_y(bins, 0);
  std::vector<int> looks(bins, 0);
  double squared = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const int b = std::min(bins - 1, static_cast<int>(p[i] * bins));
    ++looks[b];
    sum_p[b] += p[i];
    sum_y[b] += y[i];
    squared += (p[i] - y[i]) * (p[i] - y[i]);
  }
  double ece = 0;
  for (int b = 0; b < bins; ++b) {
    if (looks[b] == 0) continue;
    ece += static_cast<double>(looks[b]) / p.size() * std::abs(sum_p[b] / looks[b] - sum_y[b] / looks[b]);
    if (out) {
      (*out)[b].looks = looks[b];
      (*out)[b].mean_posterior = sum_p[b] / looks[b];
      (*out)[b].observed = sum_y[b] / looks[b];
    }
  }
  return {ece, p.empty() ? 0 : squared / p.size()};
}

}  // namespace

CalibrationReport Calibrate(const std::vector<GreenBoxTrial>& runs, int bins, double catch_margin_m) {
  SEEKSIM_THROW_UNLESS(bins >= 1 && bins <= 100, "calibration: --bins = " << bins << " must be in [1, 100]");
  SEEKSIM_THROW_UNLESS(std::isfinite(catch_margin_m) && catch_margin_m >= 0,
                       "calibration: the catch margin " << catch_margin_m << " m must be >= 0");
  CalibrationReport r;
  r.trials = static_cast<int>(runs.size());
  r.catch_margin_m = catch_margin_m;
  r.bins.resize(bins);
  for (int b = 0; b < bins; ++b) r.bins[b].low = static_cast<double>(b) / bins, r.bins[b].high = static_cast<double>(b + 1) / bins;
  std::vector<double> p;
  std::vector<bool> caught, inside;
  for (const GreenBoxTrial& t : runs) {
    for (const planner::SearchStep& s : t.result.steps) {
      if (s.outcome == planner::RegionOutcome::kUnreachable || !s.scores || !std::isfinite(s.probability)) continue;
      planner::Region catchment = s.region;
      catchment.half += Eigen::Vector2d::Constant(catch_margin_m);
      p.push_back(std::clamp(s.probability, 0.0, 1.0));
      caught.push_back(t.present && catchment.Contains(t.truth.head<2>()));
      inside.push_back(t.present && s.region.Contains(t.truth.head<2>()));
      r.holding += caught.back();
    }
  }
  r.looks = static_cast<int>(p.size());
  std::tie(r.ece, r.brier) = Score(p, caught, bins, &r.bins);
  std::tie(r.ece_footprint, r.brier_footprint) = Score(p, inside, bins, nullptr);
  return r;
}

CalibrationReport RunCalibration(const GreenBoxTrialOptions& o, const std::string& profile, int bins, std::ostream& progress) {
  SEEKSIM_THROW_UNLESS(bins >= 1 && bins <= 100, "calibration: --bins = " << bins << " must be in [1, 100]");
  const GreenBoxSummary s = RunGreenBoxTrials(o, progress);
  CalibrationReport r = Calibrate(s.runs, bins, o.view.catch_margin);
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
  std::snprintf(line, sizeof line,
                "  expected calibration error (ece) %.4f\n  Brier score %.4f\n"
                "  against the footprint alone (no catch margin of %.3f m): ece %.4f, Brier %.4f\n",
                r.ece, r.brier, r.catch_margin_m, r.ece_footprint, r.brier_footprint);
  os << line;
  return os.str();
}

nlohmann::json CalibrationJson(const CalibrationReport& r) {
  nlohmann::json bins = nlohmann::json::array();
  for (const CalibrationBin& b : r.bins) {
    bins.push_back({{"low", b.low}, {"high", b.high}, {"looks", b.looks}, {"mean_posterior", b.mean_posterior}, {"observed", b.observed}});
  }
  return {{"scenario", r.scenario},
          {"profile", r.profile},
          {"seed", r.seed},
          {"trials", r.trials},
          {"looks", r.looks},
          {"holding", r.holding},
          {"catch_margin_m", r.catch_margin_m},
          {"ece", r.ece},
          {"brier", r.brier},
          {"ece_footprint", r.ece_footprint},
          {"brier_footprint", r.brier_footprint},
          {"bins", bins}};
}

}  // namespace seeksim::scenarios
