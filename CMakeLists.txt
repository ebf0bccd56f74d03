# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Top-level build of the header-only Mesh_backtracking package for CGAL.
# It defines the INTERFACE target `CGAL::Mesh_backtracking`, installs the headers with a CMake
# package configuration, and adds the tests, examples and benchmarks.

cmake_minimum_required(VERSION 3.18)

project(CGAL_Mesh_backtracking
  VERSION 0.1.0
  DESCRIPTION "Mesh quality improvement by back-tracking for CGAL"
  LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(MESH_BACKTRACKING_IS_TOP_LEVEL ON)
else()
  set(MESH_BACKTRACKING_IS_TOP_LEVEL OFF)
endif()

# Release by default (single-configuration generators only).
get_property(_mb_multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(MESH_BACKTRACKING_IS_TOP_LEVEL AND NOT _mb_multi_config AND NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING
      "Build type: Release, Debug, RelWithDebInfo or MinSizeRel" FORCE)
endif()

if(NOT CMAKE_CXX_STANDARD)
  set(CMAKE_CXX_STANDARD 17)
endif()
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(MESH_BACKTRACKING_BUILD_TESTS "Build the tests of Mesh_backtracking" ${MESH_BACKTRACKING_IS_TOP_LEVEL})
option(MESH_BACKTRACKING_BUILD_EXAMPLES "Build the examples of Mesh_backtracking" ${MESH_BACKTRACKING_IS_TOP_LEVEL})
option(MESH_BACKTRACKING_BUILD_PYTHON
  "Build the Python module mesh_backtracking when Python's headers, numpy and pybind11 are found" ${MESH_BACKTRACKING_IS_TOP_LEVEL})
option(MESH_BACKTRACKING_BUILD_BENCHMARK "Build the benchmarks of Mesh_backtracking" OFF)
option(MESH_BACKTRACKING_BUILD_FUZZERS
  "Build the libFuzzer programs of the tests (needs Clang; see test/Mesh_backtracking/fuzz)" OFF)
option(MESH_BACKTRACKING_SANITIZE
  "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer, the C++ library's \
assertions and the package's expensive checks (GCC or Clang)" OFF)

# The sanitizer build (.ci/reliability): every target, the tests included, is instrumented; any
# report ends the program with a non-zero status (no recovery), so a test with a report fails.
if(MESH_BACKTRACKING_SANITIZE)
  if(MSVC)
    message(FATAL_ERROR "MESH_BACKTRACKING_SANITIZE needs GCC or Clang")
  endif()
  # `-O1` for every target (it comes after the build type's `-O3`; the tests have their own flag,
  # MESH_BACKTRACKING_TEST_OPTIMIZATION_FLAG, `-O1` here too). test_triangulation_3.cpp with the
  # sanitizers takes 416 s of CPU to compile with GCC at -O2, 282 s at -O1, 174 s with Clang at -O1
  # (which .ci/reliability uses).
  add_compile_options(-O1 -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  add_compile_definitions(_GLIBCXX_ASSERTIONS CGAL_MESH_BACKTRACKING_CHECK_EXPENSIVE)
  message(STATUS "Mesh_backtracking: sanitizer build (address, undefined), expensive checks on")
endif()

# CTest before CGAL: CGAL's CMake files would otherwise default BUILD_TESTING to OFF.
if(MESH_BACKTRACKING_IS_TOP_LEVEL)
  include(CTest) # BUILD_TESTING (default ON) and enable_testing()
endif()

# CGAL 5.5 (Debian 12) or 6.x; GMP, MPFR and Boost come from the system.
find_package(CGAL REQUIRED)
message(STATUS "Mesh_backtracking: CGAL ${CGAL_VERSION} from ${CGAL_DIR}")

# Eigen is optional; when found, `CGAL::Eigen3_support` is available to tests and examples.
find_package(Eigen3 3.1.0 QUIET)
if(Eigen3_FOUND OR EIGEN3_FOUND)
  include(CGAL_Eigen3_support)
endif()

# TBB is optional; when found, `CGAL::TBB_support` enables the parallel mode
# (`CGAL::backtrack_optimize_mesh_3<CGAL::Parallel_tag>()`) in the tests, examples and benchmarks.
find_package(TBB QUIET)
if(TBB_FOUND)
  include(CGAL_TBB_support)
endif()
if(TARGET CGAL::TBB_support)
  message(STATUS "Mesh_backtracking: TBB found, the parallel mode is built and tested")
else()
  message(STATUS "Mesh_backtracking: TBB not found (Debian: libtbb-dev), the parallel mode is not built")
endif()

# ----------------------------------------------------------------------------------------------
# The package target
# ----------------------------------------------------------------------------------------------
include(GNUInstallDirs)

add_library(Mesh_backtracking INTERFACE)
add_library(CGAL::Mesh_backtracking ALIAS Mesh_backtracking)
target_include_directories(Mesh_backtracking INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(Mesh_backtracking INTERFACE CGAL::CGAL)
target_compile_features(Mesh_backtracking INTERFACE cxx_std_17)
# zlib (Debian: zlib1g-dev), optional: the .vtu reader inflates zlib-compressed arrays (meshio's
# default) and the binary .vtu writer compresses with it. Without it such files are refused clearly.
find_package(ZLIB QUIET)
if(ZLIB_FOUND)
  target_link_libraries(Mesh_backtracking INTERFACE ZLIB::ZLIB)
  target_compile_definitions(Mesh_backtracking INTERFACE CGAL_MESH_BACKTRACKING_HAS_ZLIB)
  set(MESH_BACKTRACKING_HAS_ZLIB ON)
else()
  set(MESH_BACKTRACKING_HAS_ZLIB OFF)
  message(STATUS "Mesh_backtracking: zlib not found (Debian: zlib1g-dev), compressed .vtu files are refused")
endif()

# ----------------------------------------------------------------------------------------------
# Installation: headers and a CMake package configuration, so that an outside project can call
# `find_package(CGAL_Mesh_backtracking)` and link `CGAL::Mesh_backtracking`.
# ----------------------------------------------------------------------------------------------
include(CMakePackageConfigHelpers)

set(MESH_BACKTRACKING_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/CGAL_Mesh_backtracking"
    CACHE STRING "Where the CMake package configuration of Mesh_backtracking is installed")

install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/"
        DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
        FILES_MATCHING PATTERN "*.h")

install(TARGETS Mesh_backtracking EXPORT CGAL_Mesh_backtrackingTargets)
install(EXPORT CGAL_Mesh_backtrackingTargets
        FILE CGAL_Mesh_backtrackingTargets.cmake
        NAMESPACE CGAL::
        DESTINATION "${MESH_BACKTRACKING_INSTALL_CMAKEDIR}")

configure_package_config_file(
  "${PROJECT_SOURCE_DIR}/cmake/CGAL_Mesh_backtrackingConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/CGAL_Mesh_backtrackingConfig.cmake"
  INSTALL_DESTINATION "${MESH_BACKTRACKING_INSTALL_CMAKEDIR}"
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/CGAL_Mesh_backtrackingConfigVersion.cmake"
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMajorVersion
  ARCH_INDEPENDENT)
install(FILES
          "${PROJECT_BINARY_DIR}/CGAL_Mesh_backtrackingConfig.cmake"
          "${PROJECT_BINARY_DIR}/CGAL_Mesh_backtrackingConfigVersion.cmake"
        DESTINATION "${MESH_BACKTRACKING_INSTALL_CMAKEDIR}")

# ----------------------------------------------------------------------------------------------
# Data (CGAL's data files shipped by Debian's libcgal-demo), tests, examples, benchmarks
# ----------------------------------------------------------------------------------------------
include(${PROJECT_SOURCE_DIR}/cmake/MeshBacktrackingData.cmake)

if(MESH_BACKTRACKING_BUILD_TESTS AND BUILD_TESTING
   AND EXISTS "${PROJECT_SOURCE_DIR}/test/Mesh_backtracking/CMakeLists.txt")
  add_subdirectory(test/Mesh_backtracking)
endif()

if(MESH_BACKTRACKING_BUILD_EXAMPLES AND EXISTS "${PROJECT_SOURCE_DIR}/examples/Mesh_backtracking/CMakeLists.txt")
  add_subdirectory(examples/Mesh_backtracking)
endif()

if(MESH_BACKTRACKING_BUILD_PYTHON AND EXISTS "${PROJECT_SOURCE_DIR}/python/CMakeLists.txt")
  add_subdirectory(python)
endif()

if(MESH_BACKTRACKING_BUILD_BENCHMARK AND EXISTS "${PROJECT_SOURCE_DIR}/benchmark/Mesh_backtracking/CMakeLists.txt")
  add_subdirectory(benchmark/Mesh_backtracking)
endif()

# The set-up commands of README.md match the build (and .ci/run runs the second one).
if(MESH_BACKTRACKING_BUILD_TESTS AND BUILD_TESTING AND TARGET backtrack_mesh
   AND EXISTS "${PROJECT_SOURCE_DIR}/README.md")
  add_test(NAME test_readme_commands
    COMMAND "${CMAKE_COMMAND}"
      "-DREADME=${PROJECT_SOURCE_DIR}/README.md"
      "-DCI_SCRIPT=${PROJECT_SOURCE_DIR}/.ci/run"
      "-DBUILD_DIR=${PROJECT_BINARY_DIR}"
      "-DMAIN_PROGRAM=$<TARGET_FILE:backtrack_mesh>"
      -P "${PROJECT_SOURCE_DIR}/cmake/check_readme_commands.cmake")
  set_tests_properties(test_readme_commands PROPERTIES TIMEOUT 30 LABELS "Mesh_backtracking;readme")
endif()
