# scenarios/training: training the green-box detector: rendered views or a stored dataset.
# Uses only the rooms below it (see scenarios/README.md).
seeksim_library(seeksim_training
  SOURCES
    dataset_training.cc
    green_box_training.cc
    model_cache.cc
    region_samples.cc
    training_tables.cc
  DEPS seeksim_datasets)
