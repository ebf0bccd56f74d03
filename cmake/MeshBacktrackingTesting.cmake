# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Helper that registers a test program of the Mesh_backtracking package.
#
#   mesh_backtracking_add_test(<name> [<source>...]
#                              [SOURCES <source>...]      # default: <name>.cpp
#                              [TEST_NAME <test>]         # the ctest name, default: <name>
#                              [ARGS <arg>...]            # command-line arguments of the test
#                              [TIMEOUT <seconds>]        # default: MESH_BACKTRACKING_TEST_TIMEOUT
#                              [LABELS <label>...]        # added to the label `Mesh_backtracking`
#                              [ENVIRONMENT <VAR=value>...]
#                              [LIBRARIES <target>...]    # linked besides CGAL::Mesh_backtracking
#                              [DEFINITIONS <macro>...]   # extra compile definitions
#                              [WORKING_DIRECTORY <dir>]  # default: the current build folder
#                              [NEEDS_DATA]               # skipped when no data is found (see below)
#                              [WILL_FAIL])               # the test passes when the program fails
#
# Every test is compiled with `MESH_BACKTRACKING_TEST_OPTIMIZATION_FLAG` (`-O2`; `-O1` in the sanitizer
# build), the debug information of `MESH_BACKTRACKING_TEST_DEBUG_FLAG` and without `NDEBUG`,
# whatever the build type, so that `assert`, `CGAL_assertion` and
# `CGAL_precondition` stay active. The test gets the data folder
# both as the compile definition `MESH_BACKTRACKING_DATA_DIR="..."` and as the environment
# variable `MESH_BACKTRACKING_DATA_DIR`; it runs in the build folder of its CMakeLists.txt.
# The target `<name>` is created, so more properties can be set after the call.

set(MESH_BACKTRACKING_TEST_TIMEOUT 300 CACHE STRING
    "Default timeout, in seconds, of a Mesh_backtracking test")
# Line tables only by default: the backtraces of the sanitizers and of a debugger still give files
# and lines, and the CGAL translation units compile about 30% faster than with `-g`
# (test_surface_mesh.cpp with the sanitizers: 244 s against 352 s). `-g` for a debugging session.
set(MESH_BACKTRACKING_TEST_DEBUG_FLAG "-g1" CACHE STRING
    "Debug information of the Mesh_backtracking tests (GCC and Clang): -g1 (line tables), -g, or -g0")

# When a dependency of some tests is missing (CGAL's data files, CGAL_ImageIO, TBB), the tests do
# not disappear: `mesh_backtracking_skip_tests()` registers each under its name as a placeholder
# that prints "SKIPPED: <reason>", which ctest reports as not run ("Skipped") and lists by name in
# its summary. Where the Debian package that the set-up command of README.md installs is present
# (its file MESH_BACKTRACKING_DEBIAN_FILE_<DEPENDENCY> exists), the dependency should have been
# found: the configuration fails instead, unless MESH_BACKTRACKING_ALLOW_SKIPPED_TESTS is ON.
option(MESH_BACKTRACKING_ALLOW_SKIPPED_TESTS
  "Register the tests whose dependency (CGAL's data, CGAL_ImageIO, TBB) is missing as skipped even \
where its Debian package is installed, instead of failing the configuration" OFF)
# The file of each Debian package, by dependency (settable, e.g. to an empty string).
if(NOT DEFINED MESH_BACKTRACKING_DEBIAN_FILE_DATA)
  set(MESH_BACKTRACKING_DEBIAN_FILE_DATA "/usr/share/doc/libcgal-dev/data.tar.gz") # libcgal-demo
endif()
if(NOT DEFINED MESH_BACKTRACKING_DEBIAN_FILE_IMAGEIO)
  set(MESH_BACKTRACKING_DEBIAN_FILE_IMAGEIO "/usr/include/CGAL/ImageIO.h") # libcgal-dev
endif()
if(NOT DEFINED MESH_BACKTRACKING_DEBIAN_FILE_TBB)
  set(MESH_BACKTRACKING_DEBIAN_FILE_TBB "/usr/include/tbb/tbb.h") # libtbb-dev
endif()
if(NOT DEFINED MESH_BACKTRACKING_DEBIAN_FILE_TETGEN)
  set(MESH_BACKTRACKING_DEBIAN_FILE_TETGEN "/usr/bin/tetgen") # tetgen
endif()
if(NOT DEFINED MESH_BACKTRACKING_DEBIAN_FILE_GMSH)
  set(MESH_BACKTRACKING_DEBIAN_FILE_GMSH "/usr/bin/gmsh") # gmsh
endif()
if(NOT DEFINED MESH_BACKTRACKING_DEBIAN_FILE_MESHIO)
  set(MESH_BACKTRACKING_DEBIAN_FILE_MESHIO "/usr/lib/python3/dist-packages/meshio/__init__.py") # python3-meshio
endif()
set(_mb_debian_package_TETGEN tetgen)
set(_mb_debian_package_GMSH gmsh)
set(_mb_debian_package_MESHIO python3-meshio)
set(_mb_debian_package_DATA libcgal-demo)
set(_mb_debian_package_IMAGEIO libcgal-dev)
set(_mb_debian_package_TBB libtbb-dev)

#   mesh_backtracking_skip_tests(<test>... DEPENDENCY <DATA|IMAGEIO|TBB|TETGEN|GMSH|MESHIO> REASON <text> [LABELS <label>...])
function(mesh_backtracking_skip_tests)
  cmake_parse_arguments(PARSE_ARGV 0 MBS "" "DEPENDENCY;REASON" "LABELS")
  set(tests ${MBS_UNPARSED_ARGUMENTS})
  set(file "${MESH_BACKTRACKING_DEBIAN_FILE_${MBS_DEPENDENCY}}")
  set(package "${_mb_debian_package_${MBS_DEPENDENCY}}")
  string(REPLACE ";" ", " names "${tests}")
  if(file AND EXISTS "${file}" AND NOT MESH_BACKTRACKING_ALLOW_SKIPPED_TESTS)
    message(FATAL_ERROR "Mesh_backtracking: ${MBS_REASON}, although the Debian package ${package} is "
                        "installed (${file} exists): the tests ${names} cannot run. Repair the "
                        "installation, or configure with -DMESH_BACKTRACKING_ALLOW_SKIPPED_TESTS=ON to "
                        "register them as skipped.")
  endif()
  foreach(test IN LISTS tests)
    add_test(NAME ${test} COMMAND "${CMAKE_COMMAND}" -E echo "SKIPPED: ${MBS_REASON}")
    set_tests_properties(${test} PROPERTIES
      SKIP_REGULAR_EXPRESSION "SKIPPED: " TIMEOUT 30 LABELS "Mesh_backtracking;skipped;${MBS_LABELS}")
  endforeach()
  message(WARNING "Mesh_backtracking: ${MBS_REASON}: the tests ${names} are registered as skipped")
endfunction()

# `-O2` by default, `-O1` in the sanitizer build (MESH_BACKTRACKING_SANITIZE), whose instrumented
# translation units compile in about two thirds of the time of `-O2` with GCC (see CMakeLists.txt).
if(MESH_BACKTRACKING_SANITIZE)
  set(_mb_default_test_optimization "-O1")
else()
  set(_mb_default_test_optimization "-O2")
endif()
set(MESH_BACKTRACKING_TEST_OPTIMIZATION_FLAG "${_mb_default_test_optimization}" CACHE STRING
    "Optimization level of the Mesh_backtracking tests (GCC and Clang), e.g. -O2 or -O1")

function(mesh_backtracking_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 MBT
    "NEEDS_DATA;WILL_FAIL"
    "TIMEOUT;WORKING_DIRECTORY;TEST_NAME"
    "SOURCES;ARGS;LABELS;ENVIRONMENT;LIBRARIES;DEFINITIONS")

  set(sources ${MBT_UNPARSED_ARGUMENTS} ${MBT_SOURCES})
  if(NOT sources)
    set(sources "${name}.cpp")
  endif()
  if(NOT MBT_TEST_NAME)
    set(MBT_TEST_NAME ${name})
  endif()
  if(MBT_NEEDS_DATA AND NOT MESH_BACKTRACKING_DATA_DIR)
    mesh_backtracking_skip_tests(${MBT_TEST_NAME} DEPENDENCY DATA LABELS ${MBT_LABELS}
      REASON "no data files (CGAL's data archive ${MESH_BACKTRACKING_DATA_ARCHIVE} not found or not extracted, MESH_BACKTRACKING_DATA_DIR not set)")
    return()
  endif()
  if(NOT MBT_TIMEOUT)
    set(MBT_TIMEOUT ${MESH_BACKTRACKING_TEST_TIMEOUT})
  endif()
  if(NOT MBT_WORKING_DIRECTORY)
    set(MBT_WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  endif()

  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE CGAL::Mesh_backtracking ${MBT_LIBRARIES})
  if(MESH_BACKTRACKING_TEST_INCLUDE_DIR)
    target_include_directories(${name} PRIVATE "${MESH_BACKTRACKING_TEST_INCLUDE_DIR}")
  endif()
  # These options come after CMAKE_CXX_FLAGS_<CONFIG> on the command line: `-UNDEBUG` cancels
  # the `-DNDEBUG` of Release builds and the optimization flag replaces `-O3`.
  if(MSVC)
    target_compile_options(${name} PRIVATE /O2 /Zi /UNDEBUG)
  else()
    target_compile_options(${name} PRIVATE ${MESH_BACKTRACKING_TEST_OPTIMIZATION_FLAG}
                           ${MESH_BACKTRACKING_TEST_DEBUG_FLAG} -UNDEBUG)
  endif()
  target_compile_definitions(${name} PRIVATE
    "MESH_BACKTRACKING_DATA_DIR=\"${MESH_BACKTRACKING_DATA_DIR}\"" ${MBT_DEFINITIONS})

  set(labels Mesh_backtracking ${MBT_LABELS})
  set(environment "MESH_BACKTRACKING_DATA_DIR=${MESH_BACKTRACKING_DATA_DIR}" ${MBT_ENVIRONMENT})
  add_test(NAME ${MBT_TEST_NAME} COMMAND ${name} ${MBT_ARGS} WORKING_DIRECTORY "${MBT_WORKING_DIRECTORY}")
  set_tests_properties(${MBT_TEST_NAME} PROPERTIES
    TIMEOUT ${MBT_TIMEOUT}
    LABELS "${labels}"
    ENVIRONMENT "${environment}")
  if(MBT_WILL_FAIL)
    set_tests_properties(${MBT_TEST_NAME} PROPERTIES WILL_FAIL TRUE)
  endif()
endfunction()
