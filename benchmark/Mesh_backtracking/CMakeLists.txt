# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The benchmark of the Mesh_backtracking package: one program, `mesh_backtracking_benchmark`,
# run by `run_benchmark.sh` (see README.md in this folder). Added by the top-level
# CMakeLists.txt with -DMESH_BACKTRACKING_BUILD_BENCHMARK=ON; it can also be configured on its
# own (`cmake -S benchmark/Mesh_backtracking -B build-benchmark`).

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.18)
  project(Mesh_backtracking_Benchmark LANGUAGES CXX)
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
else()
  get_filename_component(_mb_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
endif()

# The labeled image (liver.inr.gz) needs CGAL_ImageIO (with zlib for .gz).
find_package(CGAL REQUIRED COMPONENTS ImageIO)

# Gmsh's C++ API (Debian package libgmsh-dev) for the Gmsh peer; optional.
find_path(MESH_BACKTRACKING_GMSH_INCLUDE_DIR gmsh.h)
find_library(MESH_BACKTRACKING_GMSH_LIBRARY gmsh)

add_executable(mesh_backtracking_benchmark benchmark_mesh_3.cpp benchmark_tetgen.cpp)
target_link_libraries(mesh_backtracking_benchmark PRIVATE CGAL::Mesh_backtracking CGAL::CGAL_ImageIO)
target_include_directories(mesh_backtracking_benchmark PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}" "${_mb_root}/test/Mesh_backtracking/include")
target_compile_definitions(mesh_backtracking_benchmark PRIVATE
  "MESH_BACKTRACKING_DATA_DIR=\"${MESH_BACKTRACKING_DATA_DIR}\"")
# The parallel mode with TBB (Debian package libtbb-dev), when found.
if(NOT TARGET CGAL::TBB_support)
  find_package(TBB QUIET)
  if(TBB_FOUND)
    include(CGAL_TBB_support)
  endif()
endif()
if(TARGET CGAL::TBB_support)
  target_link_libraries(mesh_backtracking_benchmark PRIVATE CGAL::TBB_support)
else()
  message(STATUS "Mesh_backtracking benchmark: TBB not found (apt-get install libtbb-dev); no parallel mode")
endif()
# Release with -O3 whatever the build type of the rest of the project (NDEBUG: no assertions).
target_compile_options(mesh_backtracking_benchmark PRIVATE -O3 -DNDEBUG)
if(MESH_BACKTRACKING_GMSH_INCLUDE_DIR AND MESH_BACKTRACKING_GMSH_LIBRARY)
  message(STATUS "Mesh_backtracking benchmark: Gmsh from ${MESH_BACKTRACKING_GMSH_LIBRARY}")
  target_include_directories(mesh_backtracking_benchmark PRIVATE "${MESH_BACKTRACKING_GMSH_INCLUDE_DIR}")
  target_link_libraries(mesh_backtracking_benchmark PRIVATE "${MESH_BACKTRACKING_GMSH_LIBRARY}")
  target_compile_definitions(mesh_backtracking_benchmark PRIVATE MESH_BACKTRACKING_BENCHMARK_HAS_GMSH=1)
else()
  message(STATUS "Mesh_backtracking benchmark: Gmsh not found (apt-get install libgmsh-dev); no Gmsh peer")
endif()
