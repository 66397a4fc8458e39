# scenarios/experiments: scenario files and their fields, the scene catalogue, seeds, statistics and the build's identity.
# Uses only the rooms below it (see scenarios/README.md).
seeksim_library(seeksim_experiments
  SOURCES
    detection_scenario.cc
    experiment.cc
    green_box_scenario.cc
    interaction_scenario.cc
    scenario_fields.cc
    scenario_file.cc
    scene_catalog.cc
    scene_frames.cc
    scorecard.cc
    sweep_levels.cc
    target_scene_file.cc
    view_options.cc
    ${SEEKSIM_GIT_REVISION_CC}
  DEPS seeksim_planner)
# The generated revision stays out of the unity batches: a new commit recompiles it alone.
set_source_files_properties(${SEEKSIM_GIT_REVISION_CC} PROPERTIES GENERATED ON SKIP_UNITY_BUILD_INCLUSION ON)
add_dependencies(seeksim_experiments seeksim_git_revision)
target_compile_definitions(seeksim_experiments PUBLIC SEEKSIM_VERSION="${PROJECT_VERSION}"
  SEEKSIM_SCENARIOS_DIR="${CMAKE_SOURCE_DIR}/scenarios/library")
