# scenarios/cli: the seeksim verbs.
# Uses only the rooms below it (see scenarios/README.md).
seeksim_library(seeksim_cli
  SOURCES
    bench_detect_verb.cc
    bench_generate_verb.cc
    bench_interact_verb.cc
    bench_render_verb.cc
    bench_search_verb.cc
    bench_segment_verb.cc
    bench_sweep_point_verb.cc
    demo.cc
    demo_verb.cc
    detect_command.cc
    detect_verb.cc
    experiment_kinds.cc
    fit_noise_verb.cc
    frame_command.cc
    frame_options.cc
    generate_verb.cc
    interact_verb.cc
    learn_order_verb.cc
    merge_verb.cc
    check_bop_verb.cc
    render_command.cc
    render_verb.cc
    report_verb.cc
    roc_verb.cc
    calibration_verb.cc
    compare_verb.cc
    robustness_verb.cc
    run_verb.cc
    scenes_verb.cc
    segment_verb.cc
    table3_verb.cc
    train_cpt_verb.cc
    tune_verb.cc
    verb.cc
    verbs.cc
  DEPS seeksim_bench)
target_link_libraries(seeksim_cli PUBLIC CLI11::CLI11)

add_executable(seeksim seeksim_main.cc)
target_compile_options(seeksim PRIVATE ${SEEKSIM_WARNINGS})
target_link_libraries(seeksim PRIVATE seeksim_cli)
set_target_properties(seeksim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
