# planner: region search (seed 001 Algorithms 1-2) with its baselines and the
# analyzer interface; the pointing interaction (seed 000 section VII): world model, ray, state machine.
seeksim_library(seeksim_planner
  SOURCES
    region.cc
    search_options.cc
    search_episode.cc
    region_search.cc
    pointing_ray.cc
    world_model.cc
    interaction_state_machine.cc
    next_view.cc
  DEPS seeksim_detector)
