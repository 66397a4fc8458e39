cmake_minimum_required(VERSION 3.25)
project(seeksim VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Warnings are errors in project code only (dependencies come in as SYSTEM includes).
set(SEEKSIM_WARNINGS -Wall -Wextra -Werror)

# SEEKSIM_UNITY_BUILD (run.sh turns it on): each library compiles its sources in batches of 8, so
# that the headers (Eigen, OpenCV, PCL, CLI11, nlohmann/json) are parsed and their inline code
# generated once a batch rather than once a file: with Ninja, the cold build CI does took 9 min 16 s
# instead of 13 min 48 s on 2 cores (docs/testing.md). Names in anonymous namespaces must then differ
# between the files of one library.
option(SEEKSIM_UNITY_BUILD "compile each library in batches of source files" OFF)
if(SEEKSIM_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # A class of a batched file that holds a member of an anonymous-namespace type is no ODR hazard.
  list(APPEND SEEKSIM_WARNINGS -Wno-subobject-linkage)
endif()

# lld (Debian's lld, which ./run.sh installs) links the suite's executables 3 times faster than
# GNU ld; where it is missing the default linker is used.
include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=lld SEEKSIM_HAVE_LLD)
if(SEEKSIM_HAVE_LLD)
  add_link_options(-fuse-ld=lld)
endif()

# SEEKSIM_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer on everything built here
# (./run.sh test --sanitize). With clang it also instruments for coverage and builds the libFuzzer
# targets of tests/fuzz (./run.sh fuzz).
option(SEEKSIM_SANITIZE "build with ASan and UBSan (and, with clang, the fuzz targets)" OFF)
if(SEEKSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Line tables are all a sanitizer's stack trace needs (file:line); full debug info of Eigen, PCL
  # and OpenCV templates would make this build take far longer to compile and link.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options(-gline-tables-only)
  else()
    add_compile_options(-g1)
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options(-fsanitize=fuzzer-no-link)
    set(SEEKSIM_FUZZ ON)
  endif()
endif()

# SEEKSIM_PYTHON: the Python module `seeksim` (scenarios/python, pybind11), a second front end beside
# the CLI, built into build/python. Not in the sanitized build: the interpreter is not instrumented.
option(SEEKSIM_PYTHON "build the Python module seeksim (pybind11, Debian's python3)" ON)
if(SEEKSIM_SANITIZE)
  set(SEEKSIM_PYTHON OFF)
endif()
if(SEEKSIM_PYTHON)
  # The libraries link into the module's shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  # Debian's interpreter, whose python3-numpy and python3-pytest the module and its tests use (a
  # python3 earlier on PATH, a pyenv's, has neither).
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG REQUIRED)
endif()

find_package(mujoco 2.2.2 REQUIRED)
find_package(PkgConfig REQUIRED)
# OSMesa and EGL are opened with dlopen at run time (sim/gl_context.cc); their headers must exist.
pkg_check_modules(OSMESA REQUIRED osmesa)
pkg_check_modules(EGL REQUIRED egl)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(PCL 1.12 REQUIRED COMPONENTS common io)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(TBB REQUIRED)
find_package(ZLIB REQUIRED)

# The git revision goes into every JSON output. It is read at every build, not at configure time,
# into one generated source (scenarios/experiments/build_info.h declares it).
set(SEEKSIM_GIT_REVISION_CC ${CMAKE_BINARY_DIR}/generated/git_revision.cc)
add_custom_target(seeksim_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${SEEKSIM_GIT_REVISION_CC}
          -P ${CMAKE_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${SEEKSIM_GIT_REVISION_CC}
  COMMENT "Reading the git revision"
  VERBATIM)

function(seeksim_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  if(SEEKSIM_UNITY_BUILD)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${SEEKSIM_WARNINGS})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()

add_subdirectory(sim)
add_subdirectory(detector)
add_subdirectory(planner)
add_subdirectory(scenarios)

enable_testing()
add_subdirectory(tests)
if(SEEKSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
