# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Documentation of the Mesh_backtracking package, built with Doxygen. Normally added by the
# top-level CMakeLists.txt when Doxygen is found; it can also be configured on its own
# (`cmake -S doc/Mesh_backtracking -B build-doc`). Targets:
#
#   doc           writes <this build folder>/html, whose index.html is the user manual; fails on
#                 any Doxygen warning (see run_doxygen.cmake)
#   doc_figures   rewrites the figures of fig/ (in the source tree) from the optimizer's output:
#                 builds and runs fig/make_cavity_figures.cpp, then draws with gnuplot
#                 (fig/cavity_figures.gp); not part of `all`

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.18)
  project(Mesh_backtracking_Documentation LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
endif()

get_filename_component(_mb_doc_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(_mb_doc_version "")
if(DEFINED CGAL_Mesh_backtracking_VERSION)
  set(_mb_doc_version "${CGAL_Mesh_backtracking_VERSION}")
endif()

find_package(Doxygen QUIET)
if(NOT DOXYGEN_EXECUTABLE)
  message(STATUS "Mesh_backtracking: Doxygen not found, no target doc")
  return()
endif()

add_custom_target(doc
  COMMAND "${CMAKE_COMMAND}" "-DDOXYGEN=${DOXYGEN_EXECUTABLE}" "-DSOURCE_ROOT=${_mb_doc_root}"
          "-DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}" "-DVERSION=${_mb_doc_version}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/run_doxygen.cmake"
  COMMENT "Building the Mesh_backtracking documentation: ${CMAKE_CURRENT_BINARY_DIR}/html/index.html"
  VERBATIM)

# --- The figures of the user manual ---
if(NOT TARGET CGAL::Mesh_backtracking)
  find_package(CGAL QUIET)
  if(TARGET CGAL::CGAL)
    add_library(Mesh_backtracking_doc INTERFACE)
    target_include_directories(Mesh_backtracking_doc INTERFACE "${_mb_doc_root}/include")
    target_link_libraries(Mesh_backtracking_doc INTERFACE CGAL::CGAL)
    add_library(CGAL::Mesh_backtracking ALIAS Mesh_backtracking_doc)
  endif()
endif()
find_program(MESH_BACKTRACKING_GNUPLOT gnuplot)
if(TARGET CGAL::Mesh_backtracking AND MESH_BACKTRACKING_GNUPLOT)
  add_executable(make_cavity_figures EXCLUDE_FROM_ALL fig/make_cavity_figures.cpp)
  target_link_libraries(make_cavity_figures PRIVATE CGAL::Mesh_backtracking)
  set(_mb_figure_data "${CMAKE_CURRENT_BINARY_DIR}/figure_data")
  add_custom_target(doc_figures
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${_mb_figure_data}"
    COMMAND make_cavity_figures "${_mb_figure_data}"
    COMMAND "${MESH_BACKTRACKING_GNUPLOT}" -e "data='${_mb_figure_data}'; out='${CMAKE_CURRENT_SOURCE_DIR}/fig'"
            "${CMAKE_CURRENT_SOURCE_DIR}/fig/cavity_figures.gp"
    DEPENDS make_cavity_figures
    COMMENT "Drawing the figures of the user manual into ${CMAKE_CURRENT_SOURCE_DIR}/fig"
    VERBATIM)
else()
  message(STATUS "Mesh_backtracking: no CGAL or no gnuplot, no target doc_figures")
endif()
