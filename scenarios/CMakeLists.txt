# scenarios: scene catalogue, the render / bench / demo verbs and the seeksim CLI.
seeksim_library(seeksim_scenarios
  SOURCES
    scene_catalog.cc
    render_command.cc
    render_benchmark.cc
    demo.cc
    green_box_setup.cc
    green_box_training.cc
    green_box_trials.cc
    roc.cc
    search_benchmark.cc
    hand_rig.cc
    hand_trajectory.cc
    target_dataset.cc
    target_scoring.cc
    table3.cc
    detect_benchmark.cc
    detect_command.cc
    overlay_drawing.cc
    scenario_file.cc
    scenario_fields.cc
    green_box_scenario.cc
    detection_scenario.cc
    detection_trials.cc
    gnuplot.cc
    sweep_levels.cc
    robustness.cc
    frame_source.cc
    bop_dataset.cc
    worker_processes.cc
    progress_bar.cc
    dataset_generation.cc
    tuning.cc
    generate_benchmark.cc
    bop_reader.cc
    dataset_training.cc
    report.cc
    interaction_scenario.cc
    interaction_world.cc
    interaction_view.cc
    interaction_session.cc
    interact_benchmark.cc
  DEPS seeksim_planner seeksim_sim
  PRIVATE_DEPS opencv_videoio)
target_compile_definitions(seeksim_scenarios PUBLIC
  SEEKSIM_GIT_REVISION="${SEEKSIM_GIT_REVISION}" SEEKSIM_VERSION="${PROJECT_VERSION}"
  SEEKSIM_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/library")

add_executable(seeksim seeksim_main.cc)
target_compile_options(seeksim PRIVATE ${SEEKSIM_WARNINGS})
target_link_libraries(seeksim PRIVATE seeksim_scenarios CLI11::CLI11)
set_target_properties(seeksim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
