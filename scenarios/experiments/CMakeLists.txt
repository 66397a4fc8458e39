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
    scorecard.cc
    sweep_levels.cc
    target_scene_file.cc
    view_options.cc
  DEPS seeksim_planner)
target_compile_definitions(seeksim_experiments PUBLIC
  SEEKSIM_GIT_REVISION="${SEEKSIM_GIT_REVISION}" SEEKSIM_VERSION="${PROJECT_VERSION}"
  SEEKSIM_SCENARIOS_DIR="${CMAKE_SOURCE_DIR}/scenarios/library")
