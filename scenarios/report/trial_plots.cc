#include "scenarios/report/trial_plots.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "scenarios/report/gnuplot.h"
#include "sim/frame_io.h"

namespace seeksim::scenarios {
namespace {

// The data file a plot's commands read: beside its PNG.
std::string DataFile(const std::string& png) { return png + ".dat"; }

// Runs `commands`, which read `data` from DataFile(png) (written first, removed after, whatever
// gnuplot did).
void PlotWithData(const std::string& data, const std::string& commands, const std::string& png, int width, int height) {
  const std::string file = DataFile(png);
  sim::WriteTextAtomically(data, file);
  try {
    RunGnuplot(commands, png, width, height);
  } catch (...) {
    std::filesystem::remove(file);
    throw;
  }
  std::filesystem::remove(file);
}

}  // namespace

void PlotRoc(const std::string& csv, const std::string& png) { PlotRocCurves({{"ROC", csv}}, png); }

void PlotRocCurves(const std::vector<std::pair<std::string, std::string>>& curves, const std::string& png) {
  std::ostringstream gp;
  gp << "set datafile separator ','\n"
     << "set title 'Green-box search ROC over MaxProbValue'\nset xlabel 'false positive rate'\n"
     << "set ylabel 'false negative rate'\nset xrange [-0.02:1.02]\nset yrange [-0.02:1.02]\nset grid\nset key noenhanced\nplot ";
  for (size_t i = 0; i < curves.size(); ++i) {
    gp << (i ? ", " : "") << "'" << curves[i].second << "' every ::1 using 2:3 with linespoints pt " << 7 + 2 * i << " ps 0.8 lw 2 title '"
       << curves[i].first << "'";
  }
  gp << "\n";
  RunGnuplot(gp.str(), png);
}

void PlotRobustness(const RobustnessReport& r, const std::string& png) {
  const std::string data = DataFile(png);
  std::ostringstream d;
  for (const RobustnessCurve& c : r.curves) {
    d << "# " << c.fault << "\n";
    for (const RobustnessLevel& l : c.levels) d << l.level << " " << l.score.success_rate << " " << l.score.snapshots_mean << "\n";
    d << "\n\n";
  }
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
  PlotWithData(d.str(), gp.str(), png, 720, 320 * n + 60);
}

void PlotComparison(const ComparisonReport& r, const std::string& png) {
  const std::string data = DataFile(png);
  // One line a scenario: its name, then each profile's success rate and snapshots (rows are scenario-major).
  const size_t n = r.profiles.size();
  std::ostringstream d;
  for (size_t i = 0; i + n <= r.rows.size(); i += n) {
    d << r.rows[i].scenario;
    for (size_t k = 0; k < n; ++k) d << " " << r.rows[i + k].score.success_rate << " " << r.rows[i + k].score.snapshots_present_median;
    d << "\n";
  }
  std::ostringstream gp;
  gp << "set multiplot layout 2,1 title 'Profiles on the same trials (paired)'\n"
     << "set style data histograms\nset style histogram clustered gap 1\nset style fill solid 0.8 border -1\n"
     << "set grid ytics\nset key outside right top\nset xtics rotate by -20 noenhanced\nset key noenhanced\n";
  for (int panel = 0; panel < 2; ++panel) {
    gp << (panel == 0 ? "set ylabel 'success rate'\nset yrange [0:1.05]\n" : "set ylabel 'snapshots, box present (median)'\nset yrange [0:*]\n")
       << "plot ";
    for (size_t k = 0; k < n; ++k) {
      gp << (k ? ", " : "") << "'" << data << "' using " << 2 + 2 * k + panel << (k == 0 ? ":xtic(1)" : "") << " title '"
         << r.rows[k].profile << "'";
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  PlotWithData(d.str(), gp.str(), png, 900, 640);
}

void PlotCalibration(const CalibrationReport& r, const std::string& png) {
  const std::string data = DataFile(png);
  std::ostringstream d;
  for (const CalibrationBin& b : r.bins) {
    if (b.looks > 0) d << b.mean_posterior << " " << b.observed << " " << b.looks << " " << 0.5 * (b.low + b.high) << "\n";
  }
  std::ostringstream gp;
  char title[200];
  std::snprintf(title, sizeof title, "%s as %s: %d looks, ECE %.3f, Brier %.3f", r.scenario.c_str(), r.profile.c_str(), r.looks, r.ece,
                r.brier);
  gp << "set multiplot layout 2,1 title '" << title << "' noenhanced\n"
     << "set xrange [0:1]\nset yrange [0:1]\nset grid\nset key top left\nset xlabel 'posterior of the region looked at'\n"
     << "set ylabel 'share of looks at the box'\n"
     << "plot x with lines dt 2 lc rgb '#606060' title 'calibrated', '" << data
     << "' using 1:2 with linespoints pt 7 lw 2 title 'bins'\n"
     << "set yrange [0:*]\nset ylabel 'looks'\nset logscale y\nset boxwidth " << 0.9 / r.bins.size() << "\nset style fill solid 0.6\n"
     << "plot '" << data << "' using 4:3 with boxes title 'looks per bin'\nunset multiplot\n";
  PlotWithData(d.str(), gp.str(), png, 720, 720);
}

}  // namespace seeksim::scenarios
