# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Examples and command-line programs of the Mesh_backtracking package. Normally added by the
# top-level CMakeLists.txt; it can also be configured on its own.

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.18)
  project(Mesh_backtracking_Examples LANGUAGES CXX)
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
endif()

# mesh_backtracking_add_example(<name> [<source>] [LIBRARIES <target>...])
# Builds the program <name> from <source> (default: <name>.cpp), linked with
# CGAL::Mesh_backtracking, with the data folder as the compile definition
# MESH_BACKTRACKING_DATA_DIR="...". Examples are built with the flags of the build type
# (Release by default).
function(mesh_backtracking_add_example name)
  cmake_parse_arguments(PARSE_ARGV 1 MBE "" "" "LIBRARIES")
  set(sources ${MBE_UNPARSED_ARGUMENTS})
  if(NOT sources)
    set(sources "${name}.cpp")
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE CGAL::Mesh_backtracking ${MBE_LIBRARIES})
  target_compile_definitions(${name} PRIVATE
    "MESH_BACKTRACKING_DATA_DIR=\"${MESH_BACKTRACKING_DATA_DIR}\"")
endfunction()

mesh_backtracking_add_example(mesh_quality_report mesh_quality_report.cpp)

# Programs that have a folder of their own: every subfolder with a CMakeLists.txt is added (in
# alphabetical order); it can call mesh_backtracking_add_example().
file(GLOB _mb_example_subdirs LIST_DIRECTORIES true RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
     "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT _mb_example_subdirs)
foreach(_mb_dir IN LISTS _mb_example_subdirs)
  if(IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/${_mb_dir}"
     AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${_mb_dir}/CMakeLists.txt")
    add_subdirectory("${_mb_dir}")
  endif()
endforeach()

# The examples of the user manual (doc/Mesh_backtracking/examples.txt); their runs on small inputs
# are registered in test/Mesh_backtracking/doc_and_example_tests.cmake.
mesh_backtracking_add_example(backtrack_mesh_3_example)
mesh_backtracking_add_example(compare_optimizers)
mesh_backtracking_add_example(triangulation_3_from_medit)
mesh_backtracking_add_example(custom_quality_measure)
mesh_backtracking_add_example(visitor_progress)
# The triangle optimizers, when their headers are there.
get_filename_component(_mb_include "${CMAKE_CURRENT_SOURCE_DIR}/../../include/CGAL" ABSOLUTE)
if(EXISTS "${_mb_include}/backtrack_optimize_mesh_2.h")
  mesh_backtracking_add_example(backtrack_mesh_2_example)
endif()
if(EXISTS "${_mb_include}/backtrack_optimize_surface_mesh.h")
  mesh_backtracking_add_example(backtrack_surface_mesh_example)
endif()
