# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Tests of the Mesh_backtracking package. Normally added by the top-level CMakeLists.txt; it can
# also be configured on its own (`cmake -S test/Mesh_backtracking -B build-test`).

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.18)
  project(Mesh_backtracking_Tests LANGUAGES CXX)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(CGAL REQUIRED)
  get_filename_component(_mb_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
  add_library(Mesh_backtracking INTERFACE)
  add_library(CGAL::Mesh_backtracking ALIAS Mesh_backtracking)
  target_include_directories(Mesh_backtracking INTERFACE "${_mb_root}/include")
  target_link_libraries(Mesh_backtracking INTERFACE CGAL::CGAL)
  include("${_mb_root}/cmake/MeshBacktrackingData.cmake")
  find_package(TBB QUIET)
  if(TBB_FOUND)
    include(CGAL_TBB_support)
  endif()
  set(MESH_BACKTRACKING_STANDALONE_TESTS ON)
  enable_testing()
else()
  get_filename_component(_mb_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
  set(MESH_BACKTRACKING_STANDALONE_TESTS OFF)
endif()

# `mesh_backtracking_add_test(...)`: see cmake/MeshBacktrackingTesting.cmake.
set(MESH_BACKTRACKING_TEST_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/include")
include("${_mb_root}/cmake/MeshBacktrackingTesting.cmake")

# --- The check macros themselves: a failing check must fail the test program ---
mesh_backtracking_add_test(test_check SOURCES test_check_fails.cpp ARGS pass LABELS check)
foreach(mode check msg close close_nan equal)
  if(mode STREQUAL "check")
    set(_name test_check_fails)
  else()
    set(_name test_check_fails_${mode})
  endif()
  add_test(NAME ${_name} COMMAND test_check ${mode})
  set_tests_properties(${_name} PROPERTIES WILL_FAIL TRUE TIMEOUT 30 LABELS "Mesh_backtracking;check")
endforeach()
# The failure message names the file, the line and the expression.
add_test(NAME test_check_fails_message COMMAND test_check check)
set_tests_properties(test_check_fails_message PROPERTIES
  PASS_REGULAR_EXPRESSION "test_check_fails\\.cpp:[0-9]+: check failed: false"
  TIMEOUT 30 LABELS "Mesh_backtracking;check")

# --- Quality measures and quality reports ---
mesh_backtracking_add_test(test_quality_measures LABELS quality)
mesh_backtracking_add_test(test_quality_report LABELS quality TIMEOUT 600)

# --- Installation: install the package into a prefix in the build tree, then configure, build
#     and run an outside project that uses find_package(CGAL_Mesh_backtracking) ---
if(NOT MESH_BACKTRACKING_STANDALONE_TESTS)
  add_test(NAME test_install_consumer
    COMMAND "${CMAKE_COMMAND}"
      "-DMB_PACKAGE_BINARY_DIR=${CGAL_Mesh_backtracking_BINARY_DIR}"
      "-DMB_PREFIX=${CMAKE_CURRENT_BINARY_DIR}/install_test/prefix"
      "-DMB_CONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer"
      "-DMB_CONSUMER_BINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test/build"
      "-DMB_GENERATOR=${CMAKE_GENERATOR}"
      "-DMB_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
      "-DMB_CGAL_DIR=${CGAL_DIR}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake")
  set_tests_properties(test_install_consumer PROPERTIES
    TIMEOUT 600 LABELS "Mesh_backtracking;install"
    RESOURCE_LOCK install_prefix)
endif()

# --- Tests whose dependency is missing: a failed configuration where the Debian package is
#     installed, tests reported as skipped elsewhere (configures this folder four times) ---
if(NOT MESH_BACKTRACKING_STANDALONE_TESTS)
  add_test(NAME test_missing_test_dependencies
    COMMAND "${CMAKE_COMMAND}"
      "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}"
      "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/dependency_test"
      "-DDATA_DIR=${MESH_BACKTRACKING_DATA_DIR}"
      "-DGENERATOR=${CMAKE_GENERATOR}"
      "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
      "-DCGAL_DIR=${CGAL_DIR}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/run_dependency_test.cmake")
  set_tests_properties(test_missing_test_dependencies PROPERTIES TIMEOUT 600 LABELS "Mesh_backtracking;cmake")
endif()

# --- optimizer tests ---
# The tests of the optimizer are registered in optimizer_tests.cmake (same folder), with
# mesh_backtracking_add_test(...).
include("${CMAKE_CURRENT_SOURCE_DIR}/optimizer_tests.cmake" OPTIONAL)

# --- Fuzz targets: the corpus and the regression inputs replayed; the libFuzzer programs with
#     MESH_BACKTRACKING_BUILD_FUZZERS ---
include("${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_tests.cmake")

# --- The order of the tests: with `ctest -j N`, the longest start first (COST, their seconds in the
#     sanitizer build on 2 cores, where they are the longest; the order is the same in the ordinary
#     build), so that no long test runs alone at the end while the other cores are idle. Without it, a
#     clean build has no timing data and ctest starts the tests in the order of their definition ---
set(_mb_test_costs
  test_surface_mesh 250 test_c3t3_implicit 210 test_robustness_3 190 fuzz_regressions_optimizer 150
  test_triangulation_3_tool 80 test_triangulation_3 70 test_robustness_3_random 60
  example_compare_optimizers 30 test_mesh_2_random 28 test_missing_test_dependencies 25
  test_c3t3_polyhedral 22 backtrack_mesh_interrupted 20 backtrack_mesh_demo 20)
while(_mb_test_costs)
  list(POP_FRONT _mb_test_costs _mb_t _mb_cost)
  if(TEST ${_mb_t})
    set_tests_properties(${_mb_t} PROPERTIES COST ${_mb_cost})
  endif()
endwhile()

# --- Slower builds (sanitizers, debug): every timeout multiplied ---
set(MESH_BACKTRACKING_TEST_TIMEOUT_FACTOR 1 CACHE STRING
    "Factor applied to the timeout of every Mesh_backtracking test (e.g. 4 for a sanitizer build)")
if(NOT MESH_BACKTRACKING_TEST_TIMEOUT_FACTOR EQUAL 1)
  get_property(_mb_all_tests DIRECTORY PROPERTY TESTS)
  foreach(_mb_t IN LISTS _mb_all_tests)
    get_test_property(${_mb_t} TIMEOUT _mb_timeout)
    if(_mb_timeout)
      math(EXPR _mb_timeout "${_mb_timeout} * ${MESH_BACKTRACKING_TEST_TIMEOUT_FACTOR}")
      set_tests_properties(${_mb_t} PROPERTIES TIMEOUT ${_mb_timeout})
    endif()
  endforeach()
endif()
