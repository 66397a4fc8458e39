# scenarios: everything that runs an experiment, in rooms stacked from the ground up; each room is one
# library that links only the room below it, so an include that runs the wrong way fails to link.
add_subdirectory(experiments)
add_subdirectory(setup)
add_subdirectory(datasets)
add_subdirectory(training)
add_subdirectory(trials)
add_subdirectory(report)
add_subdirectory(interaction)
add_subdirectory(bench)
add_subdirectory(cli)
if(SEEKSIM_PYTHON)
  add_subdirectory(python)
endif()
