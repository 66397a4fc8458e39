# planner: region search (seed 001), view planning, pointing interaction (seed 000 section VII).
# As with detector/, the target exists so that dependencies run one way from the start.
add_library(seeksim_planner INTERFACE)
target_link_libraries(seeksim_planner INTERFACE seeksim_detector)
