#include "scenarios/report/trial_plots.h"

#include <filesystem>
#include <sstream>

#include "scenarios/report/gnuplot.h"
#include "sim/frame_io.h"

namespace seeksim::scenarios {

void PlotRoc(const std::string& csv, const std::string& png) {
  std::ostringstream gp;
  gp << "set datafile separator ','\n"
     << "set title 'Green-box search ROC over MaxProbValue'\nset xlabel 'false positive rate'\n"
     << "set ylabel 'false negative rate'\nset xrange [-0.02:1.02]\nset yrange [-0.02:1.02]\nset grid\n"
     << "plot '" << csv << "' every ::1 using 2:3 with linespoints pt 7 ps 0.6 title 'ROC'\n";
  RunGnuplot(gp.str(), png);
}

void PlotRobustness(const RobustnessReport& r, const std::string& png) {
  const std::string data = png + ".dat";
  std::ostringstream d;
  for (const RobustnessCurve& c : r.curves) {
    d << "# " << c.fault << "\n";
    for (const RobustnessLevel& l : c.levels) d << l.level << " " << l.score.success_rate << " " << l.score.snapshots_mean << "\n";
    d << "\n\n";
  }
  sim::WriteTextAtomically(d.str(), data);
  const int n = static_cast<int>(r.curves.size());
  std::ostringstream gp;
  gp << "set multiplot layout " << n << ",1 title '" << r.scenario << ": success rate against injected fault ("
     << r.trials << " trials per level)'\nset yrange [-0.02:1.05]\nset y2range [0:*]\nset ytics nomirror\n"
     << "set y2tics\nset ylabel 'success rate'\nset y2label 'snapshots per trial'\nset grid\nset key bottom left\n";
  for (int i = 0; i < n; ++i) {
    gp << "set xlabel '" << r.curves[i].fault << "'\n"
       << "plot '" << data << "' index " << i << " using 1:2 with linespoints pt 7 lw 2 title 'success', "
       << "'' index " << i << " using 1:3 axes x1y2 with linespoints pt 5 dt 2 title 'snapshots', "
       << "0.9 with lines lc rgb '#606060' dt 3 lw 2 title '90%'\n";
  }
  gp << "unset multiplot\n";
  try {
    RunGnuplot(gp.str(), png, 720, 320 * n + 60);
  } catch (...) {
    std::filesystem::remove(data);
    throw;
  }
  std::filesystem::remove(data);
}

}  // namespace seeksim::scenarios
