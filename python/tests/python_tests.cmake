# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The tests of the Python module (included by python/CMakeLists.txt), run by
# ${Python3_EXECUTABLE} with PYTHONPATH=${CMAKE_BINARY_DIR}/python. They read meshes with meshio
# (Debian: python3-meshio) and need CGAL's data (libcgal-demo) and TetGen (tetgen); Gmsh (gmsh)
# adds a mesh written by Gmsh 4.1 to the command-line test.

set(_mb_py_tests "${CMAKE_CURRENT_SOURCE_DIR}/tests")
set(_mb_py_work "${CMAKE_CURRENT_BINARY_DIR}/tests")
set(_mb_py_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")

execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import meshio" RESULT_VARIABLE _mb_py_meshio
                OUTPUT_QUIET ERROR_QUIET)
find_program(MESH_BACKTRACKING_TETGEN tetgen)
find_program(MESH_BACKTRACKING_GMSH gmsh)

function(_mb_python_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "ARGS;FIXTURES" ${ARGN})
  add_test(NAME ${name} COMMAND "${Python3_EXECUTABLE}" ${T_ARGS})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${_mb_py_env}" TIMEOUT ${T_TIMEOUT}
                       LABELS "Mesh_backtracking;python")
  if(T_FIXTURES)
    set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED "${T_FIXTURES}")
  endif()
endfunction()

_mb_python_test(python_bad_input TIMEOUT 60 ARGS "${_mb_py_tests}/test_bad_input.py")

if(NOT _mb_py_meshio EQUAL 0 OR NOT MESH_BACKTRACKING_TETGEN OR NOT MESH_BACKTRACKING_DATA_DIR)
  message(STATUS "Mesh_backtracking: the Python module's tests on meshes are skipped: they need meshio for "
                 "${Python3_EXECUTABLE} (python3-meshio), tetgen and CGAL's data (libcgal-demo)")
  return()
endif()

add_test(NAME python_tetgen_meshes
  COMMAND "${CMAKE_COMMAND}" "-DTETGEN=${MESH_BACKTRACKING_TETGEN}"
          "-DDATA_DIR=${MESH_BACKTRACKING_DATA_DIR}" "-DOUT_DIR=${_mb_py_work}/tetgen"
          "-DSURFACES=elephant" -P "${PROJECT_SOURCE_DIR}/test/Mesh_backtracking/cli/make_tetgen_meshes.cmake")
set_tests_properties(python_tetgen_meshes PROPERTIES FIXTURES_SETUP mb_python_meshes TIMEOUT 300
                     LABELS "Mesh_backtracking;python")
set(_mb_py_gmsh_mesh "")
if(MESH_BACKTRACKING_GMSH)
  set(_mb_py_gmsh_mesh "${_mb_py_work}/ball41.msh")
  add_test(NAME python_gmsh_mesh
    COMMAND "${MESH_BACKTRACKING_GMSH}" -3 -format msh41 -bin "${_mb_py_tests}/ball.geo" -o "${_mb_py_gmsh_mesh}")
  set_tests_properties(python_gmsh_mesh PROPERTIES FIXTURES_SETUP mb_python_meshes TIMEOUT 120
                       LABELS "Mesh_backtracking;python")
else()
  message(STATUS "Mesh_backtracking: no gmsh: the Python command-line test reads no file written by Gmsh")
endif()

set(_mb_py_meshes "${_mb_py_work}/tetgen/elephant_pY.1.mesh" "${_mb_py_work}/tetgen/elephant_q.1.mesh")
_mb_python_test(python_optimize_tetrahedra TIMEOUT 300 FIXTURES mb_python_meshes
  ARGS "${_mb_py_tests}/test_tetrahedra.py" ${_mb_py_meshes})
_mb_python_test(python_optimize_triangles TIMEOUT 300
  ARGS "${_mb_py_tests}/test_triangles.py" "${MESH_BACKTRACKING_DATA_DIR}/meshes/cow.off"
       "${MESH_BACKTRACKING_DATA_DIR}/meshes/man.off" "${MESH_BACKTRACKING_DATA_DIR}/meshes/elephant-with-holes.off")
_mb_python_test(python_command_line TIMEOUT 300 FIXTURES mb_python_meshes
  ARGS "${_mb_py_tests}/test_cli.py" "${_mb_py_work}/tetgen/elephant_pY.1.mesh"
       "${MESH_BACKTRACKING_DATA_DIR}/meshes/cow.off" "${_mb_py_work}/cli" ${_mb_py_gmsh_mesh})
