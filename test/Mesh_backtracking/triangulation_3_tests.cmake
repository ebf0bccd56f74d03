# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Tests of the Triangulation_3 path: the MEDIT reader and writer (<CGAL/Mesh_backtracking/IO/medit.h>),
# back-tracking on Triangulation_3 meshes (Mesh_3 output, MEDIT files, TetGen meshes written at
# test time) and the command-line program backtrack_mesh (examples/Mesh_backtracking/backtrack_mesh).
# Included from optimizer_tests.cmake, in the folder of test/Mesh_backtracking/CMakeLists.txt,
# after mesh_backtracking_add_test() is defined.
#
# The program's tests find it through a file written when its folder is configured; they are
# skipped when the program is not built (MESH_BACKTRACKING_BUILD_EXAMPLES=OFF, standalone tests).
# The TetGen meshes need the `tetgen` program and the data files.

set(_mb_t3_list_dir "${CMAKE_CURRENT_LIST_DIR}")
set(_mb_t3_work "${CMAKE_CURRENT_BINARY_DIR}/triangulation_3")
set(_mb_tool_path_file "${CMAKE_BINARY_DIR}/mesh_backtracking_tool_path_$<CONFIG>.txt")

# --- TetGen meshes, written at test time (fixture) ---
find_program(MESH_BACKTRACKING_TETGEN tetgen)
set(_mb_tetgen_meshes "")
if(MESH_BACKTRACKING_TETGEN AND MESH_BACKTRACKING_DATA_DIR)
  add_test(NAME triangulation_3_tetgen_meshes
    COMMAND "${CMAKE_COMMAND}" "-DTETGEN=${MESH_BACKTRACKING_TETGEN}"
            "-DDATA_DIR=${MESH_BACKTRACKING_DATA_DIR}" "-DOUT_DIR=${_mb_t3_work}/tetgen"
            "-DSURFACES=elephant,fandisk" -P "${_mb_t3_list_dir}/cli/make_tetgen_meshes.cmake")
  set_tests_properties(triangulation_3_tetgen_meshes PROPERTIES
    FIXTURES_SETUP mb_tetgen_meshes TIMEOUT 600 LABELS "Mesh_backtracking;triangulation_3")
  # The small mesh first: the program's test runs its heavier options on the first one.
  foreach(m elephant_pY elephant_q fandisk_pY fandisk_q)
    list(APPEND _mb_tetgen_meshes "${_mb_t3_work}/tetgen/${m}.1.mesh")
  endforeach()
else()
  message(STATUS "Mesh_backtracking: no tetgen or no data: the TetGen meshes are not tested")
endif()

# --- The library on Triangulation_3 meshes ---
mesh_backtracking_add_test(test_triangulation_3
  SOURCES "${_mb_t3_list_dir}/test_triangulation_3.cpp"
  ARGS ${_mb_tetgen_meshes}
  LABELS triangulation_3
  TIMEOUT 1200)
if(_mb_tetgen_meshes)
  set_tests_properties(test_triangulation_3 PROPERTIES FIXTURES_REQUIRED mb_tetgen_meshes)
endif()

# --- The program on the TetGen meshes: round trip, boundary kept, determinism ---
if(_mb_tetgen_meshes)
  add_test(NAME test_triangulation_3_tool
    COMMAND test_triangulation_3 --tool "${_mb_tool_path_file}" ${_mb_tetgen_meshes}
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(test_triangulation_3_tool PROPERTIES
    FIXTURES_REQUIRED mb_tetgen_meshes SKIP_RETURN_CODE 77 TIMEOUT 1200
    LABELS "Mesh_backtracking;triangulation_3;tool")
endif()

if(NOT MESH_BACKTRACKING_DATA_DIR)
  mesh_backtracking_skip_tests(test_triangulation_3_tool DEPENDENCY DATA LABELS triangulation_3 tool
    REASON "no data files: the TetGen meshes of CGAL's surfaces are not tested")
endif()

# --- The program on bad input and bad command lines, one test per case ---
include("${_mb_t3_list_dir}/cli/bad_input_cases.cmake")
if(NOT TARGET CGAL::TBB_support)
  mesh_backtracking_skip_tests(backtrack_mesh_cli_threads DEPENDENCY TBB LABELS tool cli
    REASON "TBB not found: backtrack_mesh --threads is not tested")
endif()
foreach(case IN LISTS MB_CLI_BAD_INPUT_CASES MB_CLI_GOOD_CASES)
  add_test(NAME backtrack_mesh_cli_${case}
    COMMAND "${CMAKE_COMMAND}" "-DTOOL_PATH_FILE=${_mb_tool_path_file}" "-DWORK_DIR=${_mb_t3_work}/cli"
            "-DCASE=${case}" -P "${_mb_t3_list_dir}/cli/bad_input.cmake")
  set_tests_properties(backtrack_mesh_cli_${case} PROPERTIES
    SKIP_REGULAR_EXPRESSION "SKIPPED: " TIMEOUT 120 LABELS "Mesh_backtracking;tool;cli")
endforeach()

# --- The program on the files of the real programs, in every format, and its writers' round trips ---
find_program(MESH_BACKTRACKING_GMSH gmsh)
# Debian's python3-meshio is for /usr/bin/python3 (a `python3` earlier on the PATH may lack it).
set(MESH_BACKTRACKING_PYTHON "/usr/bin/python3" CACHE FILEPATH "The Python interpreter of the meshio tests")
set(_mb_has_meshio OFF)
if(EXISTS "${MESH_BACKTRACKING_PYTHON}")
  execute_process(COMMAND "${MESH_BACKTRACKING_PYTHON}" -c "import meshio, numpy" RESULT_VARIABLE _mb_meshio_status
                  OUTPUT_QUIET ERROR_QUIET)
  if(_mb_meshio_status EQUAL 0)
    set(_mb_has_meshio ON)
  endif()
endif()
set(_mb_formats_args "-DTOOL_PATH_FILE=${_mb_tool_path_file}" "-DWORK_DIR=${_mb_t3_work}/formats"
    "-DTETGEN_DIR=${_mb_t3_work}/tetgen" "-DTETGEN=${MESH_BACKTRACKING_TETGEN}"
    "-DPYTHON=${MESH_BACKTRACKING_PYTHON}" "-DGMSH=${MESH_BACKTRACKING_GMSH}")
foreach(mode tetgen meshio gmsh)
  if(mode STREQUAL "gmsh")
    set(_mb_ready "${MESH_BACKTRACKING_GMSH}")
    set(_mb_missing "no gmsh (Debian: gmsh)")
    set(_mb_dependency GMSH)
  else()
    set(_mb_ready "${_mb_tetgen_meshes}")
    if(NOT MESH_BACKTRACKING_DATA_DIR)
      set(_mb_missing "no data files")
      set(_mb_dependency DATA)
    else()
      set(_mb_missing "no tetgen (Debian: tetgen)")
      set(_mb_dependency TETGEN)
    endif()
    if(mode STREQUAL "meshio" AND NOT _mb_has_meshio)
      set(_mb_ready "")
      set(_mb_missing "no meshio for ${MESH_BACKTRACKING_PYTHON} (Debian: python3-meshio)")
      set(_mb_dependency MESHIO)
    endif()
  endif()
  if(_mb_ready)
    add_test(NAME backtrack_mesh_formats_${mode}
      COMMAND "${CMAKE_COMMAND}" ${_mb_formats_args} "-DMODE=${mode}" -P "${_mb_t3_list_dir}/cli/formats.cmake")
    set_tests_properties(backtrack_mesh_formats_${mode} PROPERTIES
      SKIP_REGULAR_EXPRESSION "SKIPPED: " TIMEOUT 600 LABELS "Mesh_backtracking;tool;formats")
    if(NOT mode STREQUAL "gmsh")
      set_tests_properties(backtrack_mesh_formats_${mode} PROPERTIES FIXTURES_REQUIRED mb_tetgen_meshes)
    endif()
  else()
    mesh_backtracking_skip_tests(backtrack_mesh_formats_${mode} DEPENDENCY ${_mb_dependency} LABELS tool formats
      REASON "${_mb_missing}: backtrack_mesh is not tested on its files")
  endif()
endforeach()

# --- The program on its built-in domain: runs, writes every output, twice the same bytes ---
add_test(NAME backtrack_mesh_demo
  COMMAND "${CMAKE_COMMAND}" "-DTOOL_PATH_FILE=${_mb_tool_path_file}" "-DWORK_DIR=${_mb_t3_work}/demo"
          -P "${_mb_t3_list_dir}/cli/demo.cmake")
set_tests_properties(backtrack_mesh_demo PROPERTIES
  SKIP_REGULAR_EXPRESSION "SKIPPED: " TIMEOUT 600 LABELS "Mesh_backtracking;tool")

# --- Robustness: near-degenerate geometry, random property tests, interruption, decisions (one program) ---
mesh_backtracking_add_test(test_robustness_3
  SOURCES "${_mb_t3_list_dir}/test_robustness_3.cpp"
  ARGS degenerate
  LABELS "triangulation_3;robustness"
  TIMEOUT 900)
if(TARGET CGAL::TBB_support)
  # The random runs draw the parallel mode too.
  target_link_libraries(test_robustness_3 PRIVATE CGAL::TBB_support)
endif()
# The random cases: seeds 1 to 300 in the ordinary build. The sanitizer build, where a case costs
# about ten times more, draws 100 other ones (seeds 301 to 400), so that the two builds together
# check 400 distinct cases.
if(MESH_BACKTRACKING_SANITIZE)
  set(_mb_random_cases 100 301)
else()
  set(_mb_random_cases 300 1)
endif()
add_test(NAME test_robustness_3_random COMMAND test_robustness_3 random ${_mb_random_cases})
add_test(NAME test_robustness_3_interrupt COMMAND test_robustness_3 interrupt 100 1000)
# The acceptance of regions (raised rounds, a NaN measure), the parallel mode's staleness check and
# the face pairing of a rebuild.
add_test(NAME test_robustness_3_decisions COMMAND test_robustness_3 decisions)
# The cavity engine called directly on a hand-built mesh and on hand-made boundaries.
add_test(NAME test_robustness_3_engine COMMAND test_robustness_3 engine)
set_tests_properties(test_robustness_3_random test_robustness_3_interrupt test_robustness_3_decisions
                     test_robustness_3_engine PROPERTIES
  TIMEOUT 900 LABELS "Mesh_backtracking;triangulation_3;robustness")

# --- The program interrupted by SIGINT and SIGTERM: no partial output, no temporary file ---
find_program(MESH_BACKTRACKING_BASH bash)
if(MESH_BACKTRACKING_BASH AND UNIX)
  add_test(NAME backtrack_mesh_interrupted
    COMMAND "${MESH_BACKTRACKING_BASH}" "${_mb_t3_list_dir}/cli/interrupt.sh" "${_mb_tool_path_file}"
            "${_mb_t3_work}/interrupt")
  set_tests_properties(backtrack_mesh_interrupted PROPERTIES
    SKIP_REGULAR_EXPRESSION "SKIPPED: " TIMEOUT 300 LABELS "Mesh_backtracking;tool;cli")
endif()
