#include "scenarios/trials/roc.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "sim/check.h"
#include "sim/frame_io.h"

namespace seeksim::scenarios {

std::vector<RocPoint> ComputeRoc(const std::vector<GreenBoxTrial>& trials) {
  std::vector<double> present, absent;
  for (const GreenBoxTrial& t : trials) {
    double best = 0;
    for (const planner::SearchStep& s : t.result.steps) best = std::max(best, s.probability);
    (t.present ? present : absent).push_back(best);
  }
  SEEKSIM_THROW_UNLESS(!present.empty() && !absent.empty(),
                       "ROC needs trials with and without the box (use --absent-rate between 0 and 1); got "
                           << present.size() << " present and " << absent.size() << " absent");
  std::vector<RocPoint> roc;
  for (int i = 0; i <= 100; ++i) {
    const double t = i / 100.0;
    RocPoint p;
    p.threshold = t;
    p.false_positive_rate = std::count_if(absent.begin(), absent.end(), [&](double b) { return b >= t; }) /
                            static_cast<double>(absent.size());
    p.false_negative_rate = std::count_if(present.begin(), present.end(), [&](double b) { return b < t; }) /
                            static_cast<double>(present.size());
    roc.push_back(p);
  }
  return roc;
}

void WriteRocCsv(const std::vector<RocPoint>& roc, const std::string& path) {
  std::ostringstream os;
  os << "max_prob_value,false_positive_rate,false_negative_rate\n";
  for (const RocPoint& p : roc) os << p.threshold << "," << p.false_positive_rate << "," << p.false_negative_rate << "\n";
  sim::WriteTextAtomically(os.str(), path);
}


}  // namespace seeksim::scenarios
