# scenarios/python: the Python module `seeksim`, a second front end beside cli/ over the same rooms.
# build/python/seeksim/ holds the package: its Python files and the compiled part, _seeksim.
pybind11_add_module(seeksim_python MODULE NO_EXTRAS
  module.cc
  errors.cc
  to_python.cc
  frame_bindings.cc
  scene_bindings.cc
  search_bindings.cc
  detection_trial_bindings.cc
  scenario_bindings.cc
  detector_bindings.cc)
set_target_properties(seeksim_python PROPERTIES
  OUTPUT_NAME _seeksim
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/seeksim
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(seeksim_python PRIVATE seeksim_cli)
target_compile_options(seeksim_python PRIVATE ${SEEKSIM_WARNINGS})
# Worker processes (tune, generate) run the CLI's verbs.
target_compile_definitions(seeksim_python PRIVATE SEEKSIM_CLI="$<TARGET_FILE:seeksim>")
add_dependencies(seeksim_python seeksim)
foreach(file __init__.py envs.py spaces.py bench.py)
  configure_file(seeksim/${file} ${CMAKE_BINARY_DIR}/python/seeksim/${file} COPYONLY)
endforeach()
