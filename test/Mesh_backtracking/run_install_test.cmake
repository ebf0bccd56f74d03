# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Install test, run by ctest as `cmake -D... -P run_install_test.cmake`:
#  1. `cmake --install` the package of MB_PACKAGE_BINARY_DIR into the fresh prefix MB_PREFIX;
#  2. configure and build the outside project MB_CONSUMER_SOURCE_DIR in MB_CONSUMER_BINARY_DIR
#     with CMAKE_PREFIX_PATH=MB_PREFIX (it calls find_package(CGAL_Mesh_backtracking REQUIRED));
#  3. run its program and check what it prints.
# Optional: MB_GENERATOR, MB_CXX_COMPILER, MB_CGAL_DIR.

cmake_minimum_required(VERSION 3.18)

foreach(var MB_PACKAGE_BINARY_DIR MB_PREFIX MB_CONSUMER_SOURCE_DIR MB_CONSUMER_BINARY_DIR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_install_test.cmake: ${var} is not set")
  endif()
endforeach()

function(run_step what)
  message(STATUS "install test: ${what}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: '${what}' failed (${rc})\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${MB_PREFIX}" "${MB_CONSUMER_BINARY_DIR}")

# 1. Install.
run_step("install into ${MB_PREFIX}"
  "${CMAKE_COMMAND}" --install "${MB_PACKAGE_BINARY_DIR}" --prefix "${MB_PREFIX}")
foreach(f include/CGAL/Mesh_backtracking/quality_measures.h
          include/CGAL/Mesh_backtracking/Quality_report.h)
  if(NOT EXISTS "${MB_PREFIX}/${f}")
    message(FATAL_ERROR "install test: ${f} was not installed")
  endif()
endforeach()
file(GLOB_RECURSE config_files "${MB_PREFIX}/*/CGAL_Mesh_backtrackingConfig.cmake")
file(GLOB_RECURSE version_files "${MB_PREFIX}/*/CGAL_Mesh_backtrackingConfigVersion.cmake")
if(NOT config_files OR NOT version_files)
  message(FATAL_ERROR "install test: no package configuration (or version file) was installed")
endif()

# 2. Configure and build the outside project against the installed package only.
set(configure_args -S "${MB_CONSUMER_SOURCE_DIR}" -B "${MB_CONSUMER_BINARY_DIR}"
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${MB_PREFIX}")
if(MB_GENERATOR)
  list(APPEND configure_args -G "${MB_GENERATOR}")
endif()
if(MB_CXX_COMPILER)
  list(APPEND configure_args "-DCMAKE_CXX_COMPILER=${MB_CXX_COMPILER}")
endif()
if(MB_CGAL_DIR)
  list(APPEND configure_args "-DCGAL_DIR=${MB_CGAL_DIR}")
endif()
run_step("configure the outside project" "${CMAKE_COMMAND}" ${configure_args})
if(NOT step_output MATCHES "CGAL_Mesh_backtracking found in ([^\n]*)")
  message(FATAL_ERROR "install test: the outside project did not report the package\n${step_output}")
endif()
string(FIND "${CMAKE_MATCH_1}" "${MB_PREFIX}" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "install test: package found in ${CMAKE_MATCH_1}, not in ${MB_PREFIX}")
endif()
run_step("build the outside project" "${CMAKE_COMMAND}" --build "${MB_CONSUMER_BINARY_DIR}" -j1)

# 3. Run it.
find_program(consumer mesh_backtracking_consumer PATHS "${MB_CONSUMER_BINARY_DIR}"
             PATH_SUFFIXES Release NO_DEFAULT_PATH)
if(NOT consumer)
  message(FATAL_ERROR "install test: the program of the outside project was not built")
endif()
run_step("run ${consumer}" "${consumer}")
message(STATUS "${step_output}")
if(NOT step_output MATCHES "radius ratio of the regular tetrahedron: 1\n")
  message(FATAL_ERROR "install test: unexpected output:\n${step_output}")
endif()
message(STATUS "install test: passed")
