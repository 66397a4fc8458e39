# scenarios/trials: closed-loop trials and what sweeps them: green-box search, detection, robustness, tuning, ROC, Table III.
# Uses only the rooms below it (see scenarios/README.md).
seeksim_library(seeksim_trials
  SOURCES
    arm_region_analyzer.cc
    detection_episode.cc
    detection_experiment.cc
    detection_trials.cc
    green_box_episode.cc
    green_box_experiment.cc
    green_box_parameters.cc
    green_box_trial_json.cc
    green_box_trials.cc
    calibration.cc
    comparison.cc
    robustness.cc
    noise_fit.cc
    colour_fit.cc
    roc.cc
    segmentation_scoring.cc
    table3.cc
    target_scoring.cc
    template_parameters.cc
    tuning.cc
  DEPS seeksim_training
  PRIVATE_DEPS opencv_imgcodecs)
