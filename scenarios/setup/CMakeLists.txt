# scenarios/setup: the scene placers: the ST12 green-box scene and its trial layout, the Baxter targets, the scripted hand.
# Uses only the rooms below it (see scenarios/README.md).
seeksim_library(seeksim_setup
  SOURCES
    green_box_layout.cc
    green_box_setup.cc
    hand_rig.cc
    hand_trajectory.cc
    target_dataset.cc
    target_placer.cc
  DEPS seeksim_experiments)
