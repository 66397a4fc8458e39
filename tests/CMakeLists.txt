# GoogleTest suites mirroring the source folders; each runs through ctest.
add_library(seeksim_test_support STATIC support/mujoco_test.cc support/baxter_view.cc)
target_include_directories(seeksim_test_support PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(seeksim_test_support PUBLIC seeksim_sim GTest::gtest GTest::gtest_main)
target_compile_options(seeksim_test_support PRIVATE ${SEEKSIM_WARNINGS})

# seeksim_test(NAME LIBRARY [COST N] [LIBS L... SOURCES] SOURCES...): a test links only the library
# of the folder it tests (and so the ones below it), so a test that reaches above its folder fails to
# link; LIBS names the few others a test needs itself (OpenCV's codecs, zlib).
# COST N (optional, before the sources): ctest starts the executable's tests first, so that a test
# that takes minutes under the sanitizers does not run alone at the end of a clean run (ctest has no
# timings from an earlier run there). Test code itself is compiled at -O1: it calls the libraries
# (built as the build type says) and compiles faster.
function(seeksim_test name library)
  cmake_parse_arguments(ARG "" "COST" "LIBS;SOURCES" ${ARGN})
  set(cost 0)
  if(ARG_COST)
    set(cost ${ARG_COST})
  endif()
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${SEEKSIM_WARNINGS} -O1)
  target_link_libraries(${name} PRIVATE seeksim_test_support ${library} ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    SEEKSIM_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata"
    SEEKSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SEEKSIM_CLI="$<TARGET_FILE:seeksim>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 600 COST ${cost})
endfunction()
include(GoogleTest)

# One executable per source folder: each is linked (and, at build time, listed by
# gtest_discover_tests) once per build, so 75 executables of one file each cost the two builds of a
# clean CI run about 6 minutes of linking; ctest still runs every test in its own process.
seeksim_test(sim_test seeksim_sim
  LIBS TBB::tbb opencv_calib3d opencv_imgcodecs ZLIB::ZLIB  # cv::projectPoints is the distortion's reference
  SOURCES sim/world_test.cc sim/camera_model_test.cc sim/gl_context_test.cc sim/renderer_test.cc
  sim/point_cloud_test.cc sim/sensor_noise_test.cc sim/colour_camera_test.cc sim/lens_distortion_test.cc
  sim/write_queue_test.cc sim/video_file_test.cc sim/arm_test.cc sim/ground_truth_test.cc
  sim/frame_io_test.cc sim/yaml_fields_test.cc sim/option_schema_test.cc sim/json_fields_test.cc
  sim/files_test.cc sim/pcd_file_test.cc sim/image_file_test.cc sim/rgbd_frame_test.cc
  sim/fault_injection_test.cc)
seeksim_test(detector_fusion_test seeksim_detector LIBS opencv_imgcodecs SOURCES
  detector/fusion/bayes_net_test.cc detector/fusion/sensor_order_test.cc detector/fusion/box_pose_fit_test.cc
  detector/fusion/sensors_test.cc detector/fusion/fusion_detector_test.cc detector/fusion/paper_sensors_test.cc)
seeksim_test(detector_graph_test seeksim_detector
  detector/graph/constraints_test.cc detector/graph/matcher_test.cc detector/graph/scene_graph_test.cc
  detector/graph/check_order_test.cc detector/graph/plane_segmentation_test.cc detector/graph/cell_planes_test.cc
  detector/graph/up_direction_test.cc detector/graph/pointing_detection_test.cc
  detector/graph/pointing_tracker_test.cc detector/graph/kitchen_perception_test.cc)
seeksim_test(planner_test seeksim_planner
  planner/region_search_test.cc planner/pointing_ray_test.cc planner/world_model_test.cc
  planner/next_view_test.cc planner/interaction_state_machine_test.cc planner/search_options_test.cc
  planner/search_episode_test.cc)
seeksim_test(scenarios_setup_test seeksim_setup
  scenarios/setup/hand_trajectory_test.cc scenarios/setup/target_dataset_test.cc
  scenarios/setup/hand_rig_test.cc scenarios/setup/green_box_layout_test.cc)
seeksim_test(scenarios_experiments_test seeksim_experiments
  scenarios/experiments/scene_catalog_test.cc scenarios/experiments/interaction_scenario_test.cc
  scenarios/experiments/scenario_file_test.cc scenarios/experiments/scorecard_test.cc
  scenarios/experiments/option_tables_test.cc scenarios/experiments/build_info_test.cc)
seeksim_test(scenarios_interaction_test seeksim_interaction
  scenarios/interaction/interaction_session_test.cc scenarios/interaction/interaction_world_test.cc)
seeksim_test(scenarios_datasets_test seeksim_datasets LIBS opencv_imgcodecs SOURCES
  scenarios/datasets/frame_file_test.cc scenarios/datasets/dataset_generation_test.cc
  scenarios/datasets/object_catalogue_test.cc scenarios/datasets/ply_header_test.cc
  scenarios/datasets/worker_processes_test.cc scenarios/datasets/frame_source_test.cc)
add_dependencies(scenarios_datasets_test seeksim)
seeksim_test(scenarios_trials_test seeksim_trials LIBS opencv_imgcodecs SOURCES
  scenarios/trials/segmentation_scoring_test.cc scenarios/trials/noise_fit_test.cc
  scenarios/trials/colour_fit_test.cc scenarios/trials/tuning_test.cc scenarios/trials/second_look_test.cc
  scenarios/trials/experiment_test.cc scenarios/trials/detection_episode_test.cc scenarios/trials/calibration_test.cc)
add_dependencies(scenarios_trials_test seeksim)
# The training tests go first (COST): the green-box model cache's tests take minutes.
seeksim_test(scenarios_training_test seeksim_training COST 500
  scenarios/training/dataset_training_test.cc scenarios/training/green_box_training_test.cc
  scenarios/training/training_tables_test.cc)
seeksim_test(scenarios_report_test seeksim_report scenarios/report/report_test.cc)
seeksim_test(scenarios_cli_test seeksim_cli LIBS opencv_imgcodecs SOURCES
  scenarios/cli/cli_test.cc scenarios/cli/run_verb_test.cc scenarios/cli/verb_test.cc
  scenarios/cli/bad_input_test.cc scenarios/cli/real_frames_test.cc)
add_dependencies(scenarios_cli_test seeksim)
add_dependencies(scenarios_experiments_test seeksim)  # build_info_test runs it
# The closed-loop green-box tests share one trained model: its training is a ctest fixture, run before
# them, so that no test idles on the model cache's lock.
add_executable(scenarios_trials_green_box_trials_test scenarios/trials/green_box_trials_test.cc scenarios/trials/comparison_test.cc
  scenarios/trials/roc_test.cc)
target_compile_options(scenarios_trials_green_box_trials_test PRIVATE ${SEEKSIM_WARNINGS})
target_link_libraries(scenarios_trials_green_box_trials_test PRIVATE seeksim_test_support seeksim_trials)
target_compile_definitions(scenarios_trials_green_box_trials_test PRIVATE
  SEEKSIM_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata" SEEKSIM_CLI="$<TARGET_FILE:seeksim>")
gtest_discover_tests(scenarios_trials_green_box_trials_test DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES
  TEST_FILTER "-GreenBoxTestModel.*" PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED green_box_test_model)
add_test(NAME GreenBoxTestModel.IsTrainedOnce
  COMMAND scenarios_trials_green_box_trials_test --gtest_filter=GreenBoxTestModel.IsTrainedOnce)
set_tests_properties(GreenBoxTestModel.IsTrainedOnce PROPERTIES FIXTURES_SETUP green_box_test_model TIMEOUT 900 COST 1000)
# The fuzz targets' functions, compiled once for the regression test and (sanitized build) each libFuzzer binary.
add_library(seeksim_fuzz_targets STATIC fuzz/fuzz_targets.cc)
target_compile_options(seeksim_fuzz_targets PRIVATE ${SEEKSIM_WARNINGS})
target_link_libraries(seeksim_fuzz_targets PUBLIC seeksim_report opencv_imgcodecs)
seeksim_test(fuzz_regression_test seeksim_fuzz_targets fuzz/fuzz_regression_test.cc)
# Scale-out: a one-node Slurm cluster on localhost runs a 4-task generate array and its merge
# (skipped, exit 77, when not root or Slurm/munge are missing; ./run.sh installs them).
add_test(NAME slurm_array_test
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/slurm/slurm_array_test.sh $<TARGET_FILE:seeksim> ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm_array_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
# The rooms stack one way: no include runs against the order sim < detector < planner < scenarios/...
add_test(NAME layering_test COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.cmake)
# The Python module's tests (tests/python, Debian's python3-pytest), one ctest test a file, against
# the build's CLI; the green-box model they share is trained once by the CLI, as a fixture.
if(SEEKSIM_PYTHON)
  set(python_test_model ${CMAKE_CURRENT_BINARY_DIR}/python_test_model)
  add_test(NAME python.test_model COMMAND seeksim train-cpt --samples-per-class 300 --out ${python_test_model})
  set_tests_properties(python.test_model PROPERTIES FIXTURES_SETUP python_test_model COST 900 TIMEOUT 600)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file ${python_tests})
    get_filename_component(stem ${file} NAME_WE)
    add_test(NAME python.${stem} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
    set_tests_properties(python.${stem} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SEEKSIM_CLI=$<TARGET_FILE:seeksim>;SEEKSIM_TEST_MODEL=${python_test_model}"
      FIXTURES_REQUIRED python_test_model TIMEOUT 600 COST 200)  # started early, beside the long C++ tests
  endforeach()
endif()
