# The rooms stack one way: a source file may include headers of its own room and of the rooms below
# it, never of a room above; so may a test of the room (tests/ROOM/), which links only the room's
# library and those below it. Run as `cmake -DSOURCE_DIR=... -P check_layering.cmake`; it lists every
# include that runs the wrong way and fails if there is one. The link order of the CMake libraries
# catches back-edges to compiled code; this also catches header-only ones.
set(ROOMS sim detector planner scenarios/experiments scenarios/setup scenarios/datasets scenarios/training
  scenarios/trials scenarios/report scenarios/interaction scenarios/bench scenarios/cli scenarios/python)
list(LENGTH ROOMS room_count)
set(violations 0)
set(index 0)
foreach(room IN LISTS ROOMS)
  file(GLOB_RECURSE sources "${SOURCE_DIR}/${room}/*.h" "${SOURCE_DIR}/${room}/*.cc"
       "${SOURCE_DIR}/tests/${room}/*.h" "${SOURCE_DIR}/tests/${room}/*.cc")
  math(EXPR above "${index} + 1")
  while(above LESS room_count)
    list(GET ROOMS ${above} higher)
    foreach(source IN LISTS sources)
      file(STRINGS "${source}" lines REGEX "^#include \"${higher}/")
      foreach(line IN LISTS lines)
        file(RELATIVE_PATH rel "${SOURCE_DIR}" "${source}")
        message("${rel}: ${line}  (room ${room} may not use ${higher})")
        math(EXPR violations "${violations} + 1")
      endforeach()
    endforeach()
    math(EXPR above "${above} + 1")
  endwhile()
  math(EXPR index "${index} + 1")
endforeach()
if(violations GREATER 0)
  message(FATAL_ERROR "${violations} include(s) run against the room order: ${ROOMS}")
endif()
message("layering: ${room_count} rooms, no include runs the wrong way")
