# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Builds the documentation of Mesh_backtracking with Doxygen and fails on any warning.
#
#   cmake -DDOXYGEN=<doxygen> -DSOURCE_ROOT=<root of the repository> -DOUTPUT_DIR=<folder>
#         [-DVERSION=<x.y.z>] [-DWARN_IF_UNDOCUMENTED=YES|NO] -P run_doxygen.cmake
#
# Configures Doxyfile.in into OUTPUT_DIR/Doxyfile, writes OUTPUT_DIR/html (index.html is the user
# manual) and OUTPUT_DIR/doxygen_warnings.log, and stops with an error, listing them, if Doxygen
# wrote any warning or error. Used by the target `doc` (CMakeLists.txt of this folder) and by the
# test `doc_build_without_warnings` (test/Mesh_backtracking/doc_and_example_tests.cmake).

cmake_minimum_required(VERSION 3.18)

foreach(var DOXYGEN SOURCE_ROOT OUTPUT_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "run_doxygen.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT VERSION)
  set(VERSION "")
endif()
if(NOT WARN_IF_UNDOCUMENTED)
  set(WARN_IF_UNDOCUMENTED NO)
endif()

set(MB_DOC_SOURCE_ROOT "${SOURCE_ROOT}")
set(MB_DOC_OUTPUT_DIR "${OUTPUT_DIR}")
set(MB_DOC_VERSION "${VERSION}")
set(MB_DOC_WARNINGS "${OUTPUT_DIR}/doxygen_warnings.log")
set(MB_DOC_WARN_IF_UNDOCUMENTED "${WARN_IF_UNDOCUMENTED}")

file(MAKE_DIRECTORY "${OUTPUT_DIR}")
configure_file("${CMAKE_CURRENT_LIST_DIR}/Doxyfile.in" "${OUTPUT_DIR}/Doxyfile" @ONLY)
file(REMOVE_RECURSE "${OUTPUT_DIR}/html")
file(REMOVE "${MB_DOC_WARNINGS}")

execute_process(COMMAND "${DOXYGEN}" "${OUTPUT_DIR}/Doxyfile"
                WORKING_DIRECTORY "${OUTPUT_DIR}"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)

set(warnings "")
if(EXISTS "${MB_DOC_WARNINGS}")
  file(READ "${MB_DOC_WARNINGS}" warnings)
  string(STRIP "${warnings}" warnings)
endif()
string(STRIP "${err}" err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "doxygen failed (${status}):\n${out}\n${err}\n${warnings}")
endif()
if(NOT warnings STREQUAL "" OR NOT err STREQUAL "")
  message(FATAL_ERROR "doxygen wrote warnings (see ${MB_DOC_WARNINGS}):\n${warnings}\n${err}")
endif()
if(NOT EXISTS "${OUTPUT_DIR}/html/index.html")
  message(FATAL_ERROR "doxygen wrote no ${OUTPUT_DIR}/html/index.html")
endif()
message(STATUS "Mesh_backtracking documentation, without warnings: ${OUTPUT_DIR}/html/index.html")

# `paper_settings()` and `triangle_paper_settings()` give the paper's settings, not its procedure
# exactly: no page may claim they do, and their reference and the manual name the parts of the
# procedure that are the package's own (the strict visibility of every boundary facet, no restart
# after an alternative element, the count of ill-shaped elements in the acceptance, worst first).
set(_mb_paper_claims "")
foreach(f include/CGAL/Mesh_backtracking/parameters.h
          include/CGAL/backtrack_optimize_mesh_3.h include/CGAL/backtrack_optimize_mesh_2.h
          include/CGAL/backtrack_optimize_surface_mesh.h doc/Mesh_backtracking/Mesh_backtracking.txt)
  file(READ "${SOURCE_ROOT}/${f}" text)
  string(REGEX REPLACE "[ \t\r\n/*]+" " " text "${text}")
  string(TOLOWER "${text}" text)
  if(text MATCHES "paper's procedure exactly|paper's procedure for triangles, exactly|settings of the paper, exactly|gives the paper's procedure")
    string(APPEND _mb_paper_claims "\n  ${f}: claims the paper's procedure (\"${CMAKE_MATCH_0}\")")
  endif()
  if(f MATCHES "parameters.h$|Mesh_backtracking.txt$")
    foreach(difference "strictly visible" "restart" "more ill-shaped" "worst first")
      string(FIND "${text}" "${difference}" at)
      if(at EQUAL -1)
        string(APPEND _mb_paper_claims "\n  ${f}: the differences from the paper do not name \"${difference}\"")
      endif()
    endforeach()
  endif()
endforeach()
if(NOT _mb_paper_claims STREQUAL "")
  message(FATAL_ERROR "the paper's settings are documented as the paper's procedure:${_mb_paper_claims}")
endif()
