# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The Python module `mesh_backtracking` (pybind11), built into ${CMAKE_BINARY_DIR}/python/mesh_backtracking/:
#   PYTHONPATH=build/python /usr/bin/python3 -c "import mesh_backtracking"
# Needs Python's headers, numpy and pybind11 for the interpreter named by
# MESH_BACKTRACKING_PYTHON_EXECUTABLE (Debian: python3-dev python3-numpy python3-pybind11; the
# command-line `python3 -m mesh_backtracking` also needs python3-meshio). Skipped otherwise.

if(MESH_BACKTRACKING_SANITIZE)
  message(STATUS "Mesh_backtracking: Python module skipped in the sanitizer build (an instrumented "
                 "extension cannot be loaded by an interpreter built without the sanitizers)")
  return()
endif()

set(_mb_default_python "")
if(EXISTS "/usr/bin/python3")
  set(_mb_default_python "/usr/bin/python3")
endif()
set(MESH_BACKTRACKING_PYTHON_EXECUTABLE "${_mb_default_python}" CACHE FILEPATH
    "The Python interpreter of the module mesh_backtracking (default: /usr/bin/python3, whose packages Debian's python3-* are)")
if(NOT MESH_BACKTRACKING_PYTHON_EXECUTABLE)
  message(STATUS "Mesh_backtracking: Python module skipped: no /usr/bin/python3 (set MESH_BACKTRACKING_PYTHON_EXECUTABLE)")
  return()
endif()

if(NOT EXISTS "${MESH_BACKTRACKING_PYTHON_EXECUTABLE}")
  message(STATUS "Mesh_backtracking: Python module skipped: no interpreter ${MESH_BACKTRACKING_PYTHON_EXECUTABLE}")
  return()
endif()
set(Python3_EXECUTABLE "${MESH_BACKTRACKING_PYTHON_EXECUTABLE}")
find_package(Python3 COMPONENTS Interpreter Development NumPy QUIET)
if(NOT Python3_FOUND OR NOT Python3_Development_FOUND OR NOT Python3_NumPy_FOUND)
  message(STATUS "Mesh_backtracking: Python module skipped: ${MESH_BACKTRACKING_PYTHON_EXECUTABLE} lacks "
                 "Python's headers or numpy (Debian: apt-get install python3-dev python3-numpy python3-pybind11)")
  return()
endif()
execute_process(COMMAND "${Python3_EXECUTABLE}" -m pybind11 --cmakedir
                OUTPUT_VARIABLE _mb_pybind11_dir OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE _mb_pybind11_status ERROR_QUIET)
if(_mb_pybind11_status EQUAL 0)
  set(pybind11_DIR "${_mb_pybind11_dir}" CACHE PATH "")
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "Mesh_backtracking: Python module skipped: no pybind11 for ${Python3_EXECUTABLE} "
                 "(Debian: apt-get install python3-pybind11)")
  return()
endif()
message(STATUS "Mesh_backtracking: Python module for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, "
               "numpy ${Python3_NumPy_VERSION}, pybind11 ${pybind11_VERSION})")

set(_mb_package_dir "${CMAKE_BINARY_DIR}/python/mesh_backtracking")
# NO_EXTRAS: no link-time optimization (it adds a serial LTO link for little gain here).
pybind11_add_module(mesh_backtracking_python MODULE NO_EXTRAS mesh_backtracking_module.cpp)
set_target_properties(mesh_backtracking_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY "${_mb_package_dir}")
target_link_libraries(mesh_backtracking_python PRIVATE CGAL::Mesh_backtracking)
# Every tetrahedron measure of backtrack_mesh under `measure=` (dihedral_alpha, gamma, alpha,
# dihedral, mean_ratio); OFF: the default and the paper's (dihedral_alpha, gamma). Measured with
# GCC 12 at -O3 (Release) on one core: 57 s of CPU to compile the module with the five, 48 s with two.
option(MESH_BACKTRACKING_PYTHON_ALL_MEASURES "The Python module takes every tetrahedron measure" ON)
if(MESH_BACKTRACKING_PYTHON_ALL_MEASURES)
  target_compile_definitions(mesh_backtracking_python PRIVATE MESH_BACKTRACKING_PYTHON_ALL_MEASURES)
endif()
# The Python files, copied next to the extension (configure_file: a change re-runs CMake).
foreach(_mb_file __init__.py __main__.py)
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/mesh_backtracking/${_mb_file}" "${_mb_package_dir}/${_mb_file}" COPYONLY)
endforeach()

if(MESH_BACKTRACKING_BUILD_TESTS AND BUILD_TESTING)
  include("${CMAKE_CURRENT_SOURCE_DIR}/tests/python_tests.cmake")
endif()
