# libFuzzer targets for every loader of user input (./run.sh fuzz). Built only in the clang
# sanitizer build (SEEKSIM_SANITIZE with clang), where the libraries are instrumented for coverage.
# Seed corpora: corpus/<target>/, from the shipped files; inputs that once crashed: regressions/<target>/.
set(SEEKSIM_FUZZ_TARGETS
  scenario_yaml_fuzz:ScenarioYaml template_yaml_fuzz:TemplateYaml order_json_fuzz:OrderJson
  cpt_json_fuzz:CptJson trajectory_yaml_fuzz:TrajectoryYaml mjcf_fuzz:Mjcf model_json_fuzz:ModelJson
  dataset_json_fuzz:DatasetJson tune_csv_fuzz:TuneCsv frame_intrinsics_fuzz:FrameIntrinsics noise_preset_fuzz:NoisePreset
  frame_pcd_fuzz:FramePcd frame_png_fuzz:FramePng ply_model_fuzz:PlyModel)
foreach(pair ${SEEKSIM_FUZZ_TARGETS})
  string(REPLACE ":" ";" parts ${pair})
  list(GET parts 0 name)
  list(GET parts 1 function)
  add_executable(${name} fuzz_main.cc)
  target_compile_definitions(${name} PRIVATE SEEKSIM_FUZZ_TARGET=${function})
  target_compile_options(${name} PRIVATE ${SEEKSIM_WARNINGS})
  target_link_libraries(${name} PRIVATE seeksim_fuzz_targets)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
