# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Tests of the triangle optimizers (backtrack_optimize_mesh_2, backtrack_optimize_surface_mesh),
# included by the CMakeLists.txt of this folder. One translation unit each.

# 2D triangulations: Mesh_2 output (polygon with holes, polygon with a polyline constraint) and
# jittered grids triangulated without Delaunay. Needs no data file.
mesh_backtracking_add_test(test_mesh_2 LABELS optimizer triangles TIMEOUT 600 LIBRARIES ${_mb_tbb_library})

# Triangle surface meshes from Debian's libcgal-demo data: cow, man, elephant, fandisk with sharp
# edges, elephant with holes, and a planar grid; Surface_mesh and Polyhedron_3; with TBB, the
# parallel mode on cow.off (the same mesh on one thread as on all).
# The sanitizer build, where a run costs several times more, runs it on fewer and smaller inputs.
if(MESH_BACKTRACKING_SANITIZE)
  set(_mb_surface_args small)
else()
  set(_mb_surface_args)
endif()
mesh_backtracking_add_test(test_surface_mesh LABELS optimizer triangles NEEDS_DATA TIMEOUT 900
                           ARGS ${_mb_surface_args} LIBRARIES ${_mb_tbb_library})
add_test(NAME test_mesh_2_random COMMAND test_mesh_2 random 1000 1)
set_tests_properties(test_mesh_2_random PROPERTIES TIMEOUT 600 LABELS "Mesh_backtracking;optimizer;triangles;robustness")

# The command-line program backtrack_mesh on triangle meshes (.off, .obj, .ply, .stl: surfaces and
# 2D meshes), one test per case of cli/triangle_mesh_cases.cmake; skipped when the program is not
# built (its path is in the file that examples/Mesh_backtracking/backtrack_mesh writes) or, for the
# real surfaces, without the data files.
include("${CMAKE_CURRENT_LIST_DIR}/cli/triangle_mesh_cases.cmake")
# The meshio cases name the interpreter of Debian's python3-meshio (skipped without it).
if(MESH_BACKTRACKING_PYTHON)
  set(_mb_triangles_python "${MESH_BACKTRACKING_PYTHON}")
else()
  set(_mb_triangles_python "/usr/bin/python3")
endif()
foreach(case IN LISTS MB_CLI_TRIANGLE_GOOD_CASES MB_CLI_TRIANGLE_BAD_CASES)
  add_test(NAME backtrack_mesh_triangles_${case}
    COMMAND "${CMAKE_COMMAND}" "-DTOOL_PATH_FILE=${CMAKE_BINARY_DIR}/mesh_backtracking_tool_path_$<CONFIG>.txt"
            "-DDATA_DIR=${MESH_BACKTRACKING_DATA_DIR}" "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/triangle_meshes_cli"
            "-DCASE=${case}" "-DPYTHON=${_mb_triangles_python}" -P "${CMAKE_CURRENT_LIST_DIR}/cli/triangle_meshes.cmake")
  set_tests_properties(backtrack_mesh_triangles_${case} PROPERTIES
    SKIP_REGULAR_EXPRESSION "SKIPPED: " TIMEOUT 120 LABELS "Mesh_backtracking;tool;cli;triangles")
endforeach()
