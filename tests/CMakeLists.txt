# GoogleTest suites mirroring the source folders; each runs through ctest.
add_library(seeksim_test_support STATIC support/mujoco_test.cc)
target_include_directories(seeksim_test_support PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(seeksim_test_support PUBLIC seeksim_sim GTest::gtest GTest::gtest_main)
target_compile_options(seeksim_test_support PRIVATE ${SEEKSIM_WARNINGS})

function(seeksim_test name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${SEEKSIM_WARNINGS})
  target_link_libraries(${name} PRIVATE seeksim_test_support seeksim_scenarios)
  target_compile_definitions(${name} PRIVATE
    SEEKSIM_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata"
    SEEKSIM_CLI="$<TARGET_FILE:seeksim>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 600)
endfunction()
include(GoogleTest)

seeksim_test(sim_world_test sim/world_test.cc)
seeksim_test(sim_camera_model_test sim/camera_model_test.cc)
seeksim_test(sim_gl_context_test sim/gl_context_test.cc)
seeksim_test(sim_renderer_test sim/renderer_test.cc)
seeksim_test(sim_point_cloud_test sim/point_cloud_test.cc)
seeksim_test(sim_sensor_noise_test sim/sensor_noise_test.cc)
seeksim_test(sim_arm_test sim/arm_test.cc)
seeksim_test(sim_ground_truth_test sim/ground_truth_test.cc)
seeksim_test(sim_frame_io_test sim/frame_io_test.cc)
seeksim_test(scenarios_scene_catalog_test scenarios/scene_catalog_test.cc)
seeksim_test(scenarios_cli_test scenarios/cli_test.cc)
add_dependencies(scenarios_cli_test seeksim)
