# GoogleTest suites mirroring the source folders; each runs through ctest.
add_library(seeksim_test_support STATIC support/mujoco_test.cc support/baxter_view.cc)
target_include_directories(seeksim_test_support PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(seeksim_test_support PUBLIC seeksim_sim GTest::gtest GTest::gtest_main)
target_compile_options(seeksim_test_support PRIVATE ${SEEKSIM_WARNINGS})

# seeksim_test(NAME LIBRARY SOURCES...): a test links only the library of the folder it tests (and so
# the ones below it), so a test that reaches above its folder fails to link.
# COST N (optional, before the sources): ctest starts the executable's tests first, so that a test
# that takes minutes under the sanitizers does not run alone at the end of a clean run (ctest has no
# timings from an earlier run there). Test code itself is compiled at -O1: it calls the libraries
# (built as the build type says) and compiles faster.
function(seeksim_test name library)
  cmake_parse_arguments(ARG "" "COST" "" ${ARGN})
  set(cost 0)
  if(ARG_COST)
    set(cost ${ARG_COST})
  endif()
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_compile_options(${name} PRIVATE ${SEEKSIM_WARNINGS} -O1)
  target_link_libraries(${name} PRIVATE seeksim_test_support ${library})
  target_compile_definitions(${name} PRIVATE
    SEEKSIM_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata"
    SEEKSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SEEKSIM_CLI="$<TARGET_FILE:seeksim>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 600 COST ${cost})
endfunction()
include(GoogleTest)

seeksim_test(sim_world_test seeksim_sim sim/world_test.cc)
seeksim_test(sim_camera_model_test seeksim_sim sim/camera_model_test.cc)
seeksim_test(sim_gl_context_test seeksim_sim sim/gl_context_test.cc)
seeksim_test(sim_renderer_test seeksim_sim sim/renderer_test.cc)
seeksim_test(sim_point_cloud_test seeksim_sim sim/point_cloud_test.cc)
seeksim_test(sim_sensor_noise_test seeksim_sim sim/sensor_noise_test.cc)
seeksim_test(sim_arm_test seeksim_sim sim/arm_test.cc)
seeksim_test(sim_ground_truth_test seeksim_sim sim/ground_truth_test.cc)
seeksim_test(sim_frame_io_test seeksim_sim sim/frame_io_test.cc)
seeksim_test(scenarios_experiments_scene_catalog_test seeksim_experiments scenarios/experiments/scene_catalog_test.cc)
seeksim_test(scenarios_cli_test seeksim_cli scenarios/cli/cli_test.cc)
add_dependencies(scenarios_cli_test seeksim)
seeksim_test(scenarios_cli_bad_input_test seeksim_cli scenarios/cli/bad_input_test.cc)
add_dependencies(scenarios_cli_bad_input_test seeksim)
target_link_libraries(scenarios_cli_bad_input_test PRIVATE opencv_imgcodecs)
seeksim_test(detector_fusion_bayes_net_test seeksim_detector detector/fusion/bayes_net_test.cc)
seeksim_test(detector_fusion_box_pose_fit_test seeksim_planner detector/fusion/box_pose_fit_test.cc)
seeksim_test(detector_fusion_sensors_test seeksim_detector detector/fusion/sensors_test.cc)
seeksim_test(detector_fusion_fusion_detector_test seeksim_detector detector/fusion/fusion_detector_test.cc)
target_link_libraries(detector_fusion_fusion_detector_test PRIVATE opencv_imgcodecs)
seeksim_test(planner_region_search_test seeksim_planner planner/region_search_test.cc)
seeksim_test(planner_pointing_ray_test seeksim_planner planner/pointing_ray_test.cc)
seeksim_test(planner_world_model_test seeksim_planner planner/world_model_test.cc)
seeksim_test(planner_interaction_state_machine_test seeksim_planner planner/interaction_state_machine_test.cc)
# The closed-loop green-box tests share one trained model: its training is a ctest fixture, run before
# them, so that no test idles on the model cache's lock.
add_executable(scenarios_trials_green_box_trials_test scenarios/trials/green_box_trials_test.cc)
target_compile_options(scenarios_trials_green_box_trials_test PRIVATE ${SEEKSIM_WARNINGS})
target_link_libraries(scenarios_trials_green_box_trials_test PRIVATE seeksim_test_support seeksim_trials)
target_compile_definitions(scenarios_trials_green_box_trials_test PRIVATE
  SEEKSIM_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata" SEEKSIM_CLI="$<TARGET_FILE:seeksim>")
gtest_discover_tests(scenarios_trials_green_box_trials_test DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES
  TEST_FILTER "-GreenBoxTestModel.*" PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED green_box_test_model)
add_test(NAME GreenBoxTestModel.IsTrainedOnce
  COMMAND scenarios_trials_green_box_trials_test --gtest_filter=GreenBoxTestModel.IsTrainedOnce)
set_tests_properties(GreenBoxTestModel.IsTrainedOnce PROPERTIES FIXTURES_SETUP green_box_test_model TIMEOUT 900 COST 1000)
seeksim_test(detector_graph_constraints_test seeksim_detector detector/graph/constraints_test.cc)
seeksim_test(detector_graph_matcher_test seeksim_detector detector/graph/matcher_test.cc)
seeksim_test(detector_graph_scene_graph_test seeksim_detector detector/graph/scene_graph_test.cc)
seeksim_test(detector_graph_check_order_test seeksim_detector detector/graph/check_order_test.cc)
seeksim_test(detector_graph_plane_segmentation_test seeksim_detector detector/graph/plane_segmentation_test.cc)
seeksim_test(detector_graph_up_direction_test seeksim_detector detector/graph/up_direction_test.cc)
seeksim_test(scenarios_datasets_frame_file_test seeksim_datasets scenarios/datasets/frame_file_test.cc)
target_link_libraries(scenarios_datasets_frame_file_test PRIVATE opencv_imgcodecs)
seeksim_test(scenarios_trials_segmentation_scoring_test seeksim_trials scenarios/trials/segmentation_scoring_test.cc)
seeksim_test(scenarios_trials_noise_fit_test seeksim_trials scenarios/trials/noise_fit_test.cc)
seeksim_test(scenarios_cli_real_frames_test seeksim_cli scenarios/cli/real_frames_test.cc)
add_dependencies(scenarios_cli_real_frames_test seeksim)
seeksim_test(detector_graph_pointing_detection_test seeksim_detector detector/graph/pointing_detection_test.cc)
seeksim_test(scenarios_interaction_session_test seeksim_interaction scenarios/interaction/interaction_session_test.cc)
seeksim_test(scenarios_experiments_interaction_scenario_test seeksim_experiments scenarios/experiments/interaction_scenario_test.cc)
seeksim_test(scenarios_setup_hand_trajectory_test seeksim_setup scenarios/setup/hand_trajectory_test.cc)
seeksim_test(scenarios_setup_target_dataset_test seeksim_setup scenarios/setup/target_dataset_test.cc)
seeksim_test(sim_yaml_fields_test seeksim_sim sim/yaml_fields_test.cc)
seeksim_test(sim_json_fields_test seeksim_sim sim/json_fields_test.cc)
seeksim_test(sim_files_test seeksim_sim sim/files_test.cc)
seeksim_test(sim_rgbd_frame_test seeksim_sim sim/rgbd_frame_test.cc)
seeksim_test(detector_graph_pointing_tracker_test seeksim_detector detector/graph/pointing_tracker_test.cc)
seeksim_test(scenarios_interaction_world_test seeksim_interaction scenarios/interaction/interaction_world_test.cc)
# The fuzz targets' functions, compiled once for the regression test and (sanitized build) each libFuzzer binary.
add_library(seeksim_fuzz_targets STATIC fuzz/fuzz_targets.cc)
target_compile_options(seeksim_fuzz_targets PRIVATE ${SEEKSIM_WARNINGS})
target_link_libraries(seeksim_fuzz_targets PUBLIC seeksim_report opencv_imgcodecs)
seeksim_test(fuzz_regression_test seeksim_fuzz_targets fuzz/fuzz_regression_test.cc)
seeksim_test(sim_fault_injection_test seeksim_sim sim/fault_injection_test.cc)
seeksim_test(scenarios_experiments_scenario_file_test seeksim_experiments scenarios/experiments/scenario_file_test.cc)
seeksim_test(scenarios_datasets_dataset_generation_test seeksim_datasets scenarios/datasets/dataset_generation_test.cc)
seeksim_test(scenarios_datasets_object_catalogue_test seeksim_datasets scenarios/datasets/object_catalogue_test.cc)
add_dependencies(scenarios_datasets_dataset_generation_test seeksim)
seeksim_test(scenarios_trials_tuning_test seeksim_trials scenarios/trials/tuning_test.cc)
add_dependencies(scenarios_trials_tuning_test seeksim)
# Scale-out: a one-node Slurm cluster on localhost runs a 4-task generate array and its merge
# (skipped, exit 77, when not root or Slurm/munge are missing; ./run.sh installs them).
add_test(NAME slurm_array_test
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/slurm/slurm_array_test.sh $<TARGET_FILE:seeksim> ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm_array_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
seeksim_test(scenarios_training_dataset_training_test seeksim_training scenarios/training/dataset_training_test.cc)
seeksim_test(scenarios_training_green_box_training_test seeksim_training COST 500 scenarios/training/green_box_training_test.cc)
seeksim_test(scenarios_report_report_test seeksim_report scenarios/report/report_test.cc)
seeksim_test(scenarios_datasets_frame_source_test seeksim_datasets scenarios/datasets/frame_source_test.cc)
# The rooms stack one way: no include runs against the order sim < detector < planner < scenarios/...
add_test(NAME layering_test COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.cmake)
seeksim_test(scenarios_experiments_scorecard_test seeksim_experiments scenarios/experiments/scorecard_test.cc)
seeksim_test(scenarios_trials_experiment_test seeksim_trials scenarios/trials/experiment_test.cc)
seeksim_test(detector_graph_kitchen_perception_test seeksim_detector detector/graph/kitchen_perception_test.cc)
