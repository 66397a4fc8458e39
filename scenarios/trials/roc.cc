#include "scenarios/trials/roc.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "scenarios/trials/green_box_trials.h"
#include "sim/check.h"
#include "sim/frame_io.h"

namespace seeksim::scenarios {

std::vector<RocPoint> RerunRoc(const GreenBoxTrialOptions& options, const std::vector<double>& thresholds,
                               std::ostream& progress) {
  SEEKSIM_THROW_UNLESS(!thresholds.empty(), "roc: no MaxProbValue given");
  std::vector<RocPoint> roc;
  for (double t : thresholds) {
    SEEKSIM_THROW_UNLESS(std::isfinite(t) && t > 0 && t <= 1, "roc: MaxProbValue = " << t << " must be in (0, 1]");
    GreenBoxTrialOptions o = options;
    o.out_dir.clear();
    o.search.max_prob = t;
    o.search.min_prob = std::min(o.search.min_prob, t / 2);
    progress << "MaxProbValue " << t << ":\n";
    const GreenBoxSummary s = RunGreenBoxTrials(o, progress);
    int present = 0, absent = 0, misses = 0, false_found = 0;
    for (const GreenBoxTrial& trial : s.runs) {
      if (trial.present) {
        ++present;
        misses += !trial.success;
      } else {
        ++absent;
        false_found += DeclaredFound(trial);
      }
    }
    SEEKSIM_THROW_UNLESS(present > 0 && absent > 0, "roc needs trials with and without the box (an absent rate between 0 "
                                                    "and 1); got " << present << " present and " << absent << " absent");
    roc.push_back({t, static_cast<double>(false_found) / absent, static_cast<double>(misses) / present,
                   s.score.snapshots_mean});
  }
  return roc;
}

void WriteRocCsv(const std::vector<RocPoint>& roc, const std::string& path) {
  std::ostringstream os;
  os << "max_prob_value,false_positive_rate,false_negative_rate,snapshots_mean\n";
  for (const RocPoint& p : roc) {
    os << p.threshold << "," << p.false_positive_rate << "," << p.false_negative_rate << "," << p.snapshots_mean << "\n";
  }
  sim::WriteTextAtomically(os.str(), path);
}

int DistinctRocPoints(const std::vector<RocPoint>& roc) {
  std::vector<std::pair<double, double>> pairs;
  for (const RocPoint& p : roc) pairs.emplace_back(p.false_positive_rate, p.false_negative_rate);
  std::sort(pairs.begin(), pairs.end());
  return static_cast<int>(std::unique(pairs.begin(), pairs.end()) - pairs.begin());
}

std::optional<double> RocArea(const std::vector<RocPoint>& roc) {
  if (DistinctRocPoints(roc) < 2) return std::nullopt;
  std::vector<std::pair<double, double>> curve = {{0.0, 0.0}, {1.0, 1.0}};  // (false positives, true positives)
  for (const RocPoint& p : roc) curve.emplace_back(p.false_positive_rate, 1 - p.false_negative_rate);
  std::sort(curve.begin(), curve.end());
  double area = 0;
  for (size_t i = 1; i < curve.size(); ++i) {
    area += (curve[i].first - curve[i - 1].first) * 0.5 * (curve[i].second + curve[i - 1].second);
  }
  return area;
}

}  // namespace seeksim::scenarios
