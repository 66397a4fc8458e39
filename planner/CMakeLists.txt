# planner: region search (seed 001 Algorithms 1-2) with its baselines and the
# closed-loop analyzer; the pointing interaction's geometry (seed 000 section VII.B).
seeksim_library(seeksim_planner
  SOURCES
    region.cc
    region_search.cc
    arm_region_analyzer.cc
    pointing_ray.cc
  DEPS seeksim_detector)
