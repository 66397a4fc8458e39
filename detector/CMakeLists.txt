# detector: graph-constraint detection (seed 000) and sensor fusion (seed 001).
# The foundation issue only fixes the target and its place in the dependency order;
# the detectors themselves arrive with their own issues.
add_library(seeksim_detector INTERFACE)
target_link_libraries(seeksim_detector INTERFACE seeksim_sim)
