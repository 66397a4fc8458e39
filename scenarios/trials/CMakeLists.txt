# scenarios/trials: closed-loop trials and what sweeps them: green-box search, detection, robustness, tuning, ROC, Table III.
# Uses only the rooms below it (see scenarios/README.md).
seeksim_library(seeksim_trials
  SOURCES
    arm_region_analyzer.cc
    detection_trials.cc
    green_box_trials.cc
    robustness.cc
    roc.cc
    table3.cc
    target_scoring.cc
    tuning.cc
  DEPS seeksim_training)
