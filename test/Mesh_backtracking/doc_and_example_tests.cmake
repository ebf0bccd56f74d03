# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Tests of the documentation and of the examples of the user manual, included by
# optimizer_tests.cmake (in the folder of test/Mesh_backtracking/CMakeLists.txt):
#
#   doc_build_without_warnings   builds the documentation with Doxygen into
#                                <build>/doc/Mesh_backtracking/html and fails on any warning
#   doc_readme_usage_example     the usage example of README.md is the code of the example
#                                backtrack_mesh_3_example.cpp
#   example_<name>               runs the example <name> of examples/Mesh_backtracking on a small
#                                input (the examples are built by the build, not by the test)
#
# The example targets are created later, when examples/Mesh_backtracking is added: the runs are
# registered only when the examples are built with the package (not for the standalone tests), and
# the ones that read CGAL's data files only when they were found.

get_filename_component(_mb_de_root "${CMAKE_CURRENT_LIST_DIR}/../.." ABSOLUTE)

# --- The documentation: Doxygen without any warning ---
find_program(MESH_BACKTRACKING_DOXYGEN doxygen)
if(MESH_BACKTRACKING_DOXYGEN)
  set(_mb_de_version "")
  if(DEFINED CGAL_Mesh_backtracking_VERSION)
    set(_mb_de_version "${CGAL_Mesh_backtracking_VERSION}")
  endif()
  add_test(NAME doc_build_without_warnings
    COMMAND "${CMAKE_COMMAND}" "-DDOXYGEN=${MESH_BACKTRACKING_DOXYGEN}" "-DSOURCE_ROOT=${_mb_de_root}"
            "-DOUTPUT_DIR=${CMAKE_BINARY_DIR}/doc/Mesh_backtracking" "-DVERSION=${_mb_de_version}"
            -P "${_mb_de_root}/doc/Mesh_backtracking/run_doxygen.cmake")
  set_tests_properties(doc_build_without_warnings PROPERTIES
    TIMEOUT 300 LABELS "Mesh_backtracking;doc" RESOURCE_LOCK mesh_backtracking_doc)
else()
  message(STATUS "Mesh_backtracking: doxygen not found, the documentation is not tested")
endif()

# --- The usage example of README.md is the code of backtrack_mesh_3_example.cpp (between its
#     `//! [usage]` markers); skipped while the README has no <!-- usage-example --> block ---
add_test(NAME doc_readme_usage_example
  COMMAND "${CMAKE_COMMAND}" "-DREADME=${_mb_de_root}/README.md"
          "-DEXAMPLE=${_mb_de_root}/examples/Mesh_backtracking/backtrack_mesh_3_example.cpp"
          -P "${_mb_de_root}/doc/Mesh_backtracking/check_readme_example.cmake")
set_tests_properties(doc_readme_usage_example PROPERTIES
  SKIP_REGULAR_EXPRESSION "SKIPPED: " TIMEOUT 30 LABELS "Mesh_backtracking;doc;readme")

# --- The examples, on small inputs ---
if(MESH_BACKTRACKING_STANDALONE_TESTS OR NOT MESH_BACKTRACKING_BUILD_EXAMPLES)
  message(STATUS "Mesh_backtracking: the examples are not built with the tests, their runs are not tested")
  return()
endif()

set(_mb_de_work "${CMAKE_CURRENT_BINARY_DIR}/examples")
file(MAKE_DIRECTORY "${_mb_de_work}")

# mesh_backtracking_add_example_run(<example> [ARGS...]): runs the example target <example> in
# ${_mb_de_work}; it passes when the example returns EXIT_SUCCESS.
function(mesh_backtracking_add_example_run example)
  add_test(NAME example_${example} COMMAND ${example} ${ARGN} WORKING_DIRECTORY "${_mb_de_work}")
  set_tests_properties(example_${example} PROPERTIES TIMEOUT 120 LABELS "Mesh_backtracking;example")
endfunction()

set(_mb_de_data "${MESH_BACKTRACKING_DATA_DIR}")

# Mesh_3 on CGAL's elephant, coarse, then back-tracking.
if(_mb_de_data)
  mesh_backtracking_add_example_run(backtrack_mesh_3_example
    "${_mb_de_data}/meshes/elephant.off" backtrack_mesh_3_example.mesh 0.1)
endif()

# Mesh_3's optimizers and back-tracking on a coarse torus, 5 s at most per Mesh_3 optimizer.
mesh_backtracking_add_example_run(compare_optimizers 0.15 5)

# A user-written measure, a progress visitor with a budget: grids of 12 x 12 x 12 points.
mesh_backtracking_add_example_run(custom_quality_measure 12)
mesh_backtracking_add_example_run(visitor_progress 12 300)

# A Triangulation_3 read from a MEDIT file that TetGen writes at test time from CGAL's sphere.off.
find_program(MESH_BACKTRACKING_TETGEN tetgen)
if(_mb_de_data AND MESH_BACKTRACKING_TETGEN)
  set(_mb_de_tetgen "${_mb_de_work}/tetgen")
  add_test(NAME example_triangulation_3_from_medit_copy_input
    COMMAND "${CMAKE_COMMAND}" -E copy "${_mb_de_data}/meshes/sphere.off" "${_mb_de_tetgen}/sphere.off")
  add_test(NAME example_triangulation_3_from_medit_tetgen
    COMMAND "${MESH_BACKTRACKING_TETGEN}" -pgYQ sphere.off
    WORKING_DIRECTORY "${_mb_de_tetgen}")
  set_tests_properties(example_triangulation_3_from_medit_copy_input PROPERTIES
    FIXTURES_SETUP mb_example_sphere_off TIMEOUT 30 LABELS "Mesh_backtracking;example")
  set_tests_properties(example_triangulation_3_from_medit_tetgen PROPERTIES
    FIXTURES_REQUIRED mb_example_sphere_off FIXTURES_SETUP mb_example_sphere_mesh
    TIMEOUT 60 LABELS "Mesh_backtracking;example")
  mesh_backtracking_add_example_run(triangulation_3_from_medit
    "${_mb_de_tetgen}/sphere.1.mesh" triangulation_3_from_medit.mesh)
  set_tests_properties(example_triangulation_3_from_medit PROPERTIES FIXTURES_REQUIRED mb_example_sphere_mesh)
else()
  message(STATUS "Mesh_backtracking: no tetgen or no data files, example triangulation_3_from_medit not run")
endif()

# The triangle optimizers, when their headers are there (as in examples/Mesh_backtracking).
if(EXISTS "${_mb_de_root}/include/CGAL/backtrack_optimize_mesh_2.h")
  mesh_backtracking_add_example_run(backtrack_mesh_2_example)
endif()
if(_mb_de_data AND EXISTS "${_mb_de_root}/include/CGAL/backtrack_optimize_surface_mesh.h")
  mesh_backtracking_add_example_run(backtrack_surface_mesh_example
    "${_mb_de_data}/meshes/rotor.off" backtrack_surface_mesh_example.off)
endif()
