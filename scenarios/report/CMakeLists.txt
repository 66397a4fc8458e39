# scenarios/report: the HTML report, gnuplot plots and overlay drawing.
# Uses only the rooms below it (see scenarios/README.md).
seeksim_library(seeksim_report
  SOURCES
    gnuplot.cc
    overlay_drawing.cc
    report.cc
    trial_plots.cc
    tune_csv.cc
  DEPS seeksim_trials)
